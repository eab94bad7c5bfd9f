#pragma once
// The arm's standard Denavit–Hartenberg table: T_i = Rz(q_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
// docs/kinematics.md draws the frames and the zero pose.
#include <Eigen/Geometry>
#include <array>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"

namespace armd::arm {

struct DhParameters {
    double a_m = 0.0;
    double alpha_rad = 0.0;
    double d_m = 0.0;
    double theta_offset_rad = 0.0;
};

using DhTable = std::array<DhParameters, kJointCount>;

DhTable dh_table(const Geometry& geometry);

// Frame i expressed in frame i-1 for joint angle q.
Eigen::Isometry3d dh_transform(const DhParameters& p, double q_rad);

}  // namespace armd::arm
