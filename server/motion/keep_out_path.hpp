#pragma once
// A plan against the keep-out zones, for every way the link can time it. The board ramps each
// group by its own clock, but the host issues a step only once the channels it waits on are
// reported finished, so a step can start later than planned while others still move: the arm
// then passes through configurations the planned timeline never shows. A plan is run only as a
// form whose every possible path is proven clear (docs/motion.md, "Keep-out zones").
#include <array>

#include "arm/arm_config.hpp"
#include "common/result.hpp"
#include "motion/keep_out.hpp"
#include "motion/motion_plan.hpp"

namespace armd::motion {

using BoardPulses = std::array<int, arm::kChannelCount>;   // µs by channel, 0 = limp

// Whether the plan's path is the same however late each step is issued: every step waits on
// every channel issued before it, so nothing moves while the next group is sent.
bool lag_free(const MotionPlan& plan);

// The plan regrouped into lag-free waves: the steps planned to start together sent as one group
// (at most four channels, so its line fits the firmware's), each wave once the previous ones
// have finished. The channels of a group start and finish together, so each wave is a straight
// line in joint space. Never faster than the plan, never over its current budget.
MotionPlan in_waves(const MotionPlan& plan, const BoardPulses& start);

// Every configuration a lag-free plan passes through from `start` (a limp servo jumps to its
// first target), sampled so that no point of the arm moves more than the margin between two
// samples. Error codes: "keep_out" naming the plan's group ("group 2 of 5"), "position_unknown" (a joint stays limp
// while others move), the calibrations'.
Status check_plan(const arm::ArmConfig& arm, const KeepOut& keep_out, const BoardPulses& start, const MotionPlan& plan);

// The plan as it may run: unchanged when lag-free and clear, or when every configuration
// between its joints' extremes is clear (whatever the timing); else its waves, if they are
// clear. Error codes: check_plan's, for the form that would have run.
Result<MotionPlan> guard_plan(const arm::ArmConfig& arm, const KeepOut& keep_out, const BoardPulses& start,
                              MotionPlan plan);

}  // namespace armd::motion
