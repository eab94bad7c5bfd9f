#include "test_support.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "arm/config_loader.hpp"

namespace armd::arm::testing {

const ArmConfig& shipped_config() {
    static const ArmConfig config = [] {
        auto loaded = load_arm_config(ARMD_CONFIG_FILE);
        if (!loaded.ok()) throw std::runtime_error(loaded.error().message);
        return loaded.value();
    }();
    return config;
}

JointVector random_in_limits(const ArmConfig& arm, std::mt19937_64& rng) {
    JointVector q;
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits& l = arm.joints[i].limits;
        q[i] = std::uniform_real_distribution<double>(l.min_rad, l.max_rad)(rng);
    }
    return q;
}

JointVector random_any(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> turn(-std::numbers::pi, std::numbers::pi);
    JointVector q;
    for (int i = 0; i < kJointCount; ++i) q[i] = turn(rng);
    return q;
}

double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace armd::arm::testing
