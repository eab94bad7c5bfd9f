#include "motion/channel_pulses.hpp"

#include <cmath>
#include <string>

namespace armd::motion {

namespace {

// Rounding to the wire's whole microseconds must not carry a pulse past its limits.
Result<int> whole_us(const std::string& joint, Result<double> pulse, double min_us,
                     double max_us) {
    if (!pulse.ok()) {
        return make_error(pulse.error().code, joint + ": " + pulse.error().message);
    }
    const double rounded = std::round(pulse.value());
    if (rounded < min_us || rounded > max_us) {
        return make_error("pulse_out_of_range",
                          joint + ": " + std::to_string(rounded) + " us is outside its limits");
    }
    return static_cast<int>(rounded);
}

}  // namespace

Result<ChannelPulses> channel_pulses(const arm::ArmConfig& arm, const ArmState& state) {
    ChannelPulses pulses{};
    for (int i = 0; i < arm::kJointCount; ++i) {
        const arm::JointConfig& j = arm.joints[static_cast<std::size_t>(i)];
        const auto us = whole_us(j.name, arm::pulse_for_angle(j.calibration, state.q[i]),
                                 j.calibration.min_us, j.calibration.max_us);
        if (!us.ok()) return us.error();
        pulses[static_cast<std::size_t>(j.channel)] = us.value();
    }
    const arm::GripperCalibration& g = arm.gripper.calibration;
    const auto us = whole_us("gripper", arm::pulse_for_width(g, state.gripper_width_m), g.min_us,
                             g.max_us);
    if (!us.ok()) return us.error();
    pulses[static_cast<std::size_t>(arm.gripper.channel)] = us.value();
    return pulses;
}

arm::JointVector commanded_angles(const arm::ArmConfig& arm, const ChannelPulses& pulses) {
    arm::JointVector q;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const arm::JointConfig& j = arm.joints[static_cast<std::size_t>(i)];
        q[i] = arm::angle_for_pulse(j.calibration, pulses[static_cast<std::size_t>(j.channel)])
                   .value();
    }
    return q;
}

}  // namespace armd::motion
