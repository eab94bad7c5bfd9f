#pragma once
// The config's lumped masses placed in D-H link frames, where statics (and the KDL cross-check)
// need them.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"

namespace armd::arm {

struct LinkMass {
    double mass_kg = 0.0;
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();   // in the link's D-H frame
};

// Index k holds what D-H link k+1 carries (the link joint k moves). The gripper's masses and the
// payload (at the grip point) ride on the wrist-rotate link.
using MassModel = std::array<std::vector<LinkMass>, kJointCount>;

MassModel mass_model(const ArmConfig& arm, double payload_kg);

}  // namespace armd::arm
