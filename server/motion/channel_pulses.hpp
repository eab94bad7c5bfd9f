#pragma once
// An arm state as the six pulse widths the firmware is sent, through each servo's calibration.
// The wire carries whole microseconds.
#include <array>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"
#include "common/result.hpp"
#include "motion/arm_state.hpp"

namespace armd::motion {

using ChannelPulses = std::array<int, arm::kChannelCount>;   // µs, by board channel

// Refused, never clamped. Error codes: "pulse_out_of_range" (the message names the joint),
// "width_out_of_range" (gripper opening outside closed..open).
Result<ChannelPulses> channel_pulses(const arm::ArmConfig& arm, const ArmState& state);

// The joint angles whole-microsecond pulses stand for: where the arm really goes, rounding
// included. The pulses must be ones channel_pulses produced.
arm::JointVector commanded_angles(const arm::ArmConfig& arm, const ChannelPulses& pulses);

}  // namespace armd::motion
