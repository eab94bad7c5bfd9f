#pragma once
// A plan is what motion hands to an executor: group commands in issue order, each with the
// moving flags it waits on, so execution is driven by the device's events and never by a clock.
//
// Executing a plan: issue the steps in order; before issuing a step, wait until every channel in
// its `after` set reports not moving (its ramps from earlier steps have finished). Issuing in
// order is part of the contract: the current budget holds at every instant because the channels
// still moving when a step is issued are always a subset of those the plan expected to be moving
// then, however fast or slow the real servos turn out to be.
#include <vector>

#include "arm/servo_target.hpp"
#include "arm/supply.hpp"
#include "motion/arm_state.hpp"

namespace armd::motion {

// One firmware group: its channels start together and finish together.
struct MotionStep {
    std::vector<arm::ServoTarget> targets;
    int duration_ms = 0;      // the group's T; 0 when each channel's S sets the pace
    arm::ChannelSet after;    // issue once these channels have finished their earlier steps
    double start_s = 0.0;     // expected offsets from the plan's start, for progress and benches
    double finish_s = 0.0;

    arm::ChannelSet channels() const;
};

struct MotionPlan {
    std::vector<MotionStep> steps;
    ArmState end;   // the arm once the last step has finished

    double duration_s() const;
    arm::ChannelSet channels() const;
};

// The plan that leaves the arm where it is.
MotionPlan hold_at(const ArmState& state);

// Runs next once plan has come to rest: next's first steps also wait for every channel plan
// moves, and its offsets follow plan's duration.
void append(MotionPlan& plan, MotionPlan next);

}  // namespace armd::motion
