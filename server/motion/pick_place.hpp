#pragma once
// The building blocks of a sort cycle: pick an object up, put it down. Each approaches from above
// in joint space (power-aware), then moves the gripper straight down and up again so the jaws
// never sweep through the object or what stands around it. Every waypoint is validated before a
// plan is returned.
#include <Eigen/Core>

#include "common/result.hpp"
#include "motion/arm_state.hpp"
#include "motion/motion_model.hpp"
#include "motion/motion_plan.hpp"

namespace armd::motion {

struct PickTarget {
    Eigen::Vector3d object_top_m = Eigen::Vector3d::Zero();   // centre of its top face, base frame
    double grasp_height_m = 0.0;   // grip point above the work surface while the jaws close
    double clearance_m = 0.0;      // how far above the top the descent starts and the retreat ends
    double grip_width_m = 0.0;     // jaw opening to close to
    double roll_rad = 0.0;         // jaw orientation about the vertical
};

// Above the object with the gripper opening on the way, straight down to the grasp height, close,
// straight up. Error codes: "invalid_target" (grasp height above the object's top or below the
// surface, negative clearance), and those of plan_joint_move and plan_straight_line.
Result<MotionPlan> plan_pick(const MotionModel& model, const ArmState& from,
                             const PickTarget& target);

struct PlaceTarget {
    Eigen::Vector3d release_m = Eigen::Vector3d::Zero();   // grip point when the jaws open
    double clearance_m = 0.0;   // straight descent to the release point; 0 drops from the approach
    double release_width_m = 0.0;   // jaw opening to release to
    double roll_rad = 0.0;
};

// Above the release point, straight down, open, straight up. Error codes: "invalid_target"
// (negative clearance), and those of plan_joint_move and plan_straight_line.
Result<MotionPlan> plan_place(const MotionModel& model, const ArmState& from,
                              const PlaceTarget& target);
// plan_place in its two halves, for a job that records the object between them, with the jaws
// still closed at the release point: above it and straight down; then open and straight up.
Result<MotionPlan> plan_lower(const MotionModel& model, const ArmState& from, const PlaceTarget& target);
Result<MotionPlan> plan_let_go(const MotionModel& model, const ArmState& from, const PlaceTarget& target);

}  // namespace armd::motion
