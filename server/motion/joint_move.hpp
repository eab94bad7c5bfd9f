#pragma once
// A joint-space move: every servo whose pulse changes ramps alone at its speed cap, started when
// the power schedule says. Each servo is its own one-channel group, so a servo that has arrived
// stops drawing current while the others are still moving.
#include "common/result.hpp"
#include "motion/channel_pulses.hpp"
#include "motion/arm_state.hpp"
#include "motion/motion_model.hpp"
#include "motion/motion_plan.hpp"
#include "motion/power_schedule.hpp"

namespace armd::motion {

// Both states are checked against the calibrations before anything is planned. Error codes:
// "pulse_out_of_range", "width_out_of_range", "over_budget" (some servo alone exceeds the budget;
// not for Strategy::unbounded, the reference that ignores it).
Result<MotionPlan> plan_joint_move(const MotionModel& model, const ArmState& from,
                                   const ArmState& to, Strategy strategy = Strategy::power_aware);

// Every limp servo (pulse 0 in `now`) to its place in `target`, alone, in turn and at once (none
// limp: no steps). Nothing is known of where such a servo is, so no ramp and no current budget
// can be planned for it, nor for two of them together. Error codes: channel_pulses'.
Result<MotionPlan> first_moves(const arm::ArmConfig& arm, const ChannelPulses& now, const ArmState& target);

}  // namespace armd::motion
