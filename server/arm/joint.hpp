#pragma once
// The arm's five revolute joints, in chain order. The gripper is a sixth servo but not a degree of
// freedom, so it has no place in a JointVector.
#include <Eigen/Core>
#include <array>
#include <string_view>

namespace armd::arm {

inline constexpr int kJointCount = 5;
// Servo channels on the board (docs/protocol.md): five joints plus the gripper.
inline constexpr int kChannelCount = 6;

enum class JointId { base = 0, shoulder = 1, elbow = 2, wrist = 3, wrist_rotate = 4 };

// The names config files and JSON output use, indexed by JointId.
inline constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "base", "shoulder", "elbow", "wrist", "wrist_rotate"};

// Joint angles in radians, chain order (base first).
using JointVector = Eigen::Matrix<double, kJointCount, 1>;

// Angles a joint may take, radians. The tolerance lets a solution that lands on a limit within
// rounding (IK of a configuration on its limit) still count as inside.
struct JointLimits {
    double min_rad = 0.0;
    double max_rad = 0.0;

    bool contains(double q, double tolerance_rad = 1e-9) const {
        return q >= min_rad - tolerance_rad && q <= max_rad + tolerance_rad;
    }
};

}  // namespace armd::arm
