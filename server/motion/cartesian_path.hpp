#pragma once
// A straight line of the grip point (the vertical approach to an object and the retreat from it),
// as a chain of synchronised groups: waypoints through the IK, each group's channels starting and
// finishing together, so the firmware's linear ramps keep the grip point near the line between
// waypoints. Waypoints are added where the ramps would bow further than the tolerance.
#include "arm/pose.hpp"
#include "common/result.hpp"
#include "motion/arm_state.hpp"
#include "motion/motion_model.hpp"
#include "motion/motion_plan.hpp"

namespace armd::motion {

// From the grip pose `from` holds to `to`, position and orientation interpolated, the gripper
// unchanged. The whole path is validated before a plan is returned; nothing partial ever is.
// Error codes: the IK's ("out_of_reach", "below_table", "joint_limit", "singular"; the message
// says which waypoint), "pulse_out_of_range", "over_budget" (the joints moving together in one
// group draw more than the budget), "path_deviation" (the joints cannot follow the line within
// the tolerance: an IK branch change or a singularity on the way).
Result<MotionPlan> plan_straight_line(const MotionModel& model, const ArmState& from,
                                      const arm::Pose& to);

}  // namespace armd::motion
