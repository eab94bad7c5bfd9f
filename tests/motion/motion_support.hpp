#pragma once
// Shared by the motion tests: the shipped arm, its motion model, and an independent executor that
// runs a plan the way docs/motion.md tells an executor to, against the firmware's rules.
#include <functional>
#include <random>
#include <string>

#include "arm/arm_config.hpp"
#include "motion/arm_state.hpp"
#include "motion/channel_pulses.hpp"
#include "motion/motion_model.hpp"
#include "motion/motion_plan.hpp"

namespace armd::motion::testing {

const arm::ArmConfig& shipped_arm();
MotionModel shipped_model(const MotionSettings& settings = {});

// Where the paper's arm rests: every servo at its neutral pulse, gripper open.
ArmState neutral_state();

double deg(double degrees);
// The step as the device sends it.
std::string wire_line(const MotionStep& step);

struct Execution {
    int peak_ma = 0;               // the most the moving channels drew when a step was issued
    bool replaced_a_ramp = false;  // a step named a channel that was still moving
    double finish_s = 0.0;
    std::vector<double> start_s;         // when each step was issued
    std::vector<double> step_finish_s;   // when each step's group came to rest
    ChannelPulses end_pulses{};
};

// Issues the steps in order, each once the channels it waits on have stopped, plus a delay drawn
// from `latency_s` (the link and the executor are never instantaneous). Each group lasts as the
// firmware computes it from the channels' present pulses.
Execution execute(const MotionModel& model, const MotionPlan& plan, const ChannelPulses& start,
                  const std::function<double()>& latency_s = [] { return 0.0; });

}  // namespace armd::motion::testing
