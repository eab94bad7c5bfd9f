#pragma once
// Closed-form inverse kinematics for a grip pose: base heading from the grip point, a planar
// two-link problem at the wrist centre (law of cosines), wrist pitch from the remaining angle.
#include <array>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"
#include "arm/pose.hpp"
#include "common/result.hpp"

namespace armd::arm {

struct IkSolution {
    JointVector q = JointVector::Zero();
    bool base_flipped = false;    // base turned through pi, the arm reaching back over itself
    bool elbow_up = false;        // elbow above the shoulder-wrist line
    bool within_limits = false;   // every joint inside its configured limits
    bool clears_table = false;    // elbow and wrist axes not below the work surface

    bool usable() const { return within_limits && clears_table; }
};

// Elbow up/down for the base heading and for the heading turned through pi.
using IkCandidates = std::array<IkSolution, 4>;

// Every geometric solution, usable or not. Error codes: "below_table" (grip point under the work
// surface), "out_of_reach" (wrist centre beyond the arm's stretch or inside its folded reach),
// "singular" (grip point on the base axis, where the base heading is undefined).
Result<IkCandidates> ik_candidates(const ArmConfig& arm, const Pose& target);

// Index of the usable candidate nearest (sum of squared joint differences) to current.
// Error codes: "joint_limit" (no candidate inside the limits), "below_table" (those inside the
// limits all put the elbow or wrist below the work surface).
Result<int> choose_solution(const IkCandidates& candidates, const JointVector& current);

// ik_candidates then choose_solution: the configuration to move to.
Result<JointVector> solve_ik(const ArmConfig& arm, const Pose& target, const JointVector& current);

}  // namespace armd::arm
