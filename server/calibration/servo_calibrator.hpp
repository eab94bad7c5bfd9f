#pragma once
// The guided calibration of the servos, one joint at a time. The operator jogs the joint until
// the real arm matches a reference pose (reference_poses.hpp) and records it: what is recorded is
// the pulse the board then holds on the joint's channel, which is what put the real joint at the
// reference angle, whatever the old calibration believed. With both of a joint's references
// recorded, save() fits the servo, puts it in effect for every later move and writes it, with a
// history record, into the config file.
#include <array>
#include <filesystem>
#include <functional>
#include <optional>

#include "arm/arm_config.hpp"
#include "calibration/calibration_section.hpp"
#include "device/device.hpp"

namespace armd::calibration {

class ServoCalibrator {
public:
    // Puts a calibrated arm in effect at once (no restart, no reconnect); its errors (a job or a
    // move running: 409) leave the old one in effect.
    using ApplyFn = std::function<Status(const arm::ArmConfig&)>;

    ServoCalibrator(device::Device& device, std::filesystem::path config_file, arm::ArmConfig nominal,
                    ServoCalibrationSection saved, ApplyFn apply);

    // Reference 0 or 1 of `joint` (0..4) recorded from the board's present pulse. Error codes:
    // "link_down", "servo_limp" (the channel holds no pulse: jog the joint first),
    // "motion_running" (the joint is still moving).
    Result<ReferencePoint> record(int joint, int reference);
    void discard(int joint);
    // Error codes: "references_missing", fit_servo's, the apply's, "config_unreadable",
    // "config_syntax", "config_unwritable" (then the old calibration is back in effect).
    Result<CalibrationRecord> save(int joint);

    const std::array<std::optional<double>, 2>& recorded(int joint) const {
        return recorded_[static_cast<std::size_t>(joint)];
    }
    const ServoCalibrationSection& section() const { return section_; }
    // The arm as it is calibrated now.
    arm::ArmConfig arm() const { return calibrated_arm(nominal_, section_); }

private:
    device::Device& device_;
    std::filesystem::path config_file_;
    arm::ArmConfig nominal_;
    ServoCalibrationSection section_;
    ApplyFn apply_;
    std::array<std::array<std::optional<double>, 2>, arm::kJointCount> recorded_{};
};

}  // namespace armd::calibration
