#pragma once
// Shared by the arm tests: the shipped config and reproducible random configurations.
#include <random>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"

namespace armd::arm::testing {

// config/al5d.json, loaded once; a test fails loudly if it does not load.
const ArmConfig& shipped_config();

// Uniform inside every joint's limits.
JointVector random_in_limits(const ArmConfig& arm, std::mt19937_64& rng);

// Uniform over a full turn per joint, limits ignored: for checks that hold everywhere.
JointVector random_any(std::mt19937_64& rng);

// Rotation distance: the largest entry of R_a - R_b.
double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace armd::arm::testing
