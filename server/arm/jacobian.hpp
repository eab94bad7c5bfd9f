#pragma once
// The geometric Jacobian at the grip point.
#include <Eigen/Core>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"

namespace armd::arm {

// Rows 0-2: grip point linear velocity (m/s per rad/s); rows 3-5: angular velocity; base frame.
using Jacobian = Eigen::Matrix<double, 6, kJointCount>;

Jacobian jacobian(const Geometry& geometry, const JointVector& q);

}  // namespace armd::arm
