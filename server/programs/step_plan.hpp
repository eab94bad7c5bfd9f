#pragma once
// A program's motion step as a plan, from where the arm is: the one planner of both the check and
// the run, so that what was checked is what runs.
#include "common/result.hpp"
#include "motion/channel_pulses.hpp"
#include "motion/motion_model.hpp"
#include "motion/motion_plan.hpp"
#include "programs/program.hpp"

namespace armd::programs {

// The model with every servo's speed cap scaled by `fraction` (a speed step). Error code
// "invalid_settings".
Result<motion::MotionModel> model_at_speed(const motion::MotionModel& base, double fraction);

bool moves_arm(const Step& step);

// `from` with the servos `pulses` leaves limp where `target` puts them: where the arm is once
// first_moves towards `target` have run.
motion::ArmState with_limp_placed(const arm::ArmConfig& arm, const motion::ChannelPulses& pulses,
                                  const motion::ArmState& from, const motion::ArmState& target);

// The plan of a move_joints, move_pose or gripper step from `from` (what `pulses` leaves limp
// taken as unknown: those servos go first, alone, as every first move does). Error codes: "joint_limit"
// (naming the joint), the IK's, the planners', "position_unknown" (a straight line from a limp
// servo).
Result<motion::MotionPlan> plan_step(const motion::MotionModel& model, const motion::ChannelPulses& pulses,
                                     const motion::ArmState& from, const Step& step);

}  // namespace armd::programs
