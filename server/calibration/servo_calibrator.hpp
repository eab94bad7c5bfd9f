#pragma once
// The guided calibration of the servos, one joint at a time. The operator jogs the joint until
// the real arm matches a reference pose (reference_poses.hpp) and records it: what is recorded is
// the pulse the board then holds on the joint's channel, which is what put the real joint at the
// reference angle, whatever the old calibration believed. With both of a joint's references
// recorded, save() fits the servo, puts it in effect for every later move and writes it, with a
// history record, into the config file.
//
// The joint's end stops the same way: the operator jogs it onto one end, until it stops
// following, and marks it. Which end is told by the angle (below the middle of its limits: the
// min end); the new limit stands kEndMarginRad inside the angle held there, as the travel the
// servo must keep clear of its stop, and replaces the pulse range's bound on that side.
#include <array>
#include <filesystem>
#include <functional>
#include <optional>

#include "arm/arm_config.hpp"
#include "calibration/calibration_section.hpp"
#include "common/units.hpp"
#include "device/device.hpp"

namespace armd::calibration {

// An end stop found, not yet in effect: the caller backs the joint off to `back_off_rad` first.
struct EndMark {
    End end = End::min;
    double stop_us = 0.0;
    double limit_us = 0.0;     // the range's new bound on the stop's side
    double back_off_rad = 0.0;  // just inside it, in the calibration in effect
};

class ServoCalibrator {
public:
    static constexpr double kEndMarginRad = 3.0 * kDeg;
    // Marking both ends on one side would leave a joint that cannot move.
    static constexpr double kMinTravelRad = 30.0 * kDeg;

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
    // The end the joint holds now. Error codes: record's, "range_too_narrow" (the limit would
    // leave the joint less than kMinTravelRad to its other one).
    Result<EndMark> find_end(int joint) const;
    // The mark's limit into the joint's range, in effect and saved. Error codes: the apply's,
    // "config_unreadable", "config_syntax", "config_unwritable" (then the old range is back).
    Result<EndRecord> save_end(int joint, const EndMark& mark);

    const std::array<std::optional<double>, 2>& recorded(int joint) const {
        return recorded_[static_cast<std::size_t>(joint)];
    }
    const ServoCalibrationSection& section() const { return section_; }
    // The arm as it is calibrated now.
    arm::ArmConfig arm() const { return calibrated_arm(nominal_, section_); }

private:
    // The pulse the board holds, still, on the joint's channel. Error codes: record's.
    Result<double> held_pulse(int joint) const;

    device::Device& device_;
    std::filesystem::path config_file_;
    arm::ArmConfig nominal_;
    ServoCalibrationSection section_;
    ApplyFn apply_;
    std::array<std::array<std::optional<double>, 2>, arm::kJointCount> recorded_{};
};

}  // namespace armd::calibration
