#include "calibration/servo_calibrator.hpp"

#include <cmath>

#include "calibration/reference_poses.hpp"

namespace armd::calibration {

ServoCalibrator::ServoCalibrator(device::Device& device, std::filesystem::path config_file, arm::ArmConfig nominal,
                                 ServoCalibrationSection saved, ApplyFn apply)
    : device_(device),
      config_file_(std::move(config_file)),
      nominal_(std::move(nominal)),
      section_(std::move(saved)),
      apply_(std::move(apply)) {}

Result<double> ServoCalibrator::held_pulse(int joint) const {
    const auto& state = device_.state();
    const auto& config = nominal_.joints[static_cast<std::size_t>(joint)];
    const auto channel = static_cast<std::size_t>(config.channel);
    if (state.link != device::LinkState::ready) return make_error("link_down", "the board is not connected");
    if (state.pulses_us[channel] == 0)
        return make_error("servo_limp", "the " + config.name + " servo holds no position: jog it there first");
    if (state.moving[channel]) return make_error("motion_running", "the " + config.name + " is still moving");
    return state.pulses_us[channel];
}

Result<ReferencePoint> ServoCalibrator::record(int joint, int reference) {
    const auto pulse = held_pulse(joint);
    if (!pulse) return pulse.error();
    recorded_[static_cast<std::size_t>(joint)][static_cast<std::size_t>(reference)] = *pulse;
    return ReferencePoint{reference_poses(joint)[static_cast<std::size_t>(reference)].angle_rad, *pulse};
}

Result<EndMark> ServoCalibrator::find_end(int joint) const {
    const auto pulse = held_pulse(joint);
    if (!pulse) return pulse.error();
    const arm::ArmConfig current = arm();
    const auto& config = current.joints[static_cast<std::size_t>(joint)];
    const auto angle = arm::angle_for_pulse(config.calibration, *pulse);
    if (!angle) return angle.error();
    const auto& limits = config.limits;
    EndMark mark{.end = *angle < (limits.min_rad + limits.max_rad) / 2 ? End::min : End::max, .stop_us = *pulse};
    const int inward = mark.end == End::min ? 1 : -1;
    const double limit_rad = *angle + inward * kEndMarginRad;
    const double other_rad = mark.end == End::min ? limits.max_rad : limits.min_rad;
    if (inward * (other_rad - limit_rad) < kMinTravelRad)
        return make_error("range_too_narrow", "backed off its stop, the " + config.name +
                                                  " would have less than 30 degrees of travel left: is this its end?");
    auto limit = arm::pulse_for_angle(config.calibration, limit_rad);
    if (!limit) return limit.error();
    // Whole microseconds, as the board holds them, rounded inwards; the joint comes to rest one
    // more inside, so that no rounding of its angle back into a pulse can land outside.
    const bool top = *limit < *pulse;
    mark.limit_us = top ? std::floor(*limit) : std::ceil(*limit);
    auto back_off = arm::angle_for_pulse(config.calibration, mark.limit_us + (top ? -1 : 1));
    if (!back_off) return back_off.error();
    mark.back_off_rad = *back_off;
    return mark;
}

Result<EndRecord> ServoCalibrator::save_end(int joint, const EndMark& mark) {
    const arm::ArmConfig before = arm();
    const auto& config = before.joints[static_cast<std::size_t>(joint)];
    const PulseRange old_range{config.calibration.min_us, config.calibration.max_us};
    PulseRange range = old_range;
    // Backed off inwards: a limit below the stop's pulse is the range's top, above it its bottom.
    (mark.limit_us < mark.stop_us ? range.max_us : range.min_us) = mark.limit_us;
    ServoCalibrationSection next = section_;
    next.ranges[config.name] = range;
    const EndRecord record{.version = next.latest_version() + 1, .at = utc_now(), .joint = config.name,
                           .end = mark.end, .stop_us = mark.stop_us, .before = old_range, .after = range};
    next.end_history.push_back(record);
    if (auto applied = apply_(calibrated_arm(nominal_, next)); !applied) return applied.error();
    if (auto saved = save_servo_calibration(config_file_, next); !saved) {
        (void)apply_(before);
        return saved.error();
    }
    section_ = std::move(next);
    return record;
}

void ServoCalibrator::discard(int joint) { recorded_[static_cast<std::size_t>(joint)] = {}; }

Result<CalibrationRecord> ServoCalibrator::save(int joint) {
    const auto& pulses = recorded_[static_cast<std::size_t>(joint)];
    const auto& name = nominal_.joints[static_cast<std::size_t>(joint)].name;
    if (!pulses[0] || !pulses[1])
        return make_error("references_missing", "record both of the " + name + "'s reference poses first");
    const arm::ArmConfig before = arm();
    const auto& current = before.joints[static_cast<std::size_t>(joint)].calibration;
    const auto& refs = reference_poses(joint);
    const std::array<ReferencePoint, 2> points = {ReferencePoint{refs[0].angle_rad, *pulses[0]},
                                                  ReferencePoint{refs[1].angle_rad, *pulses[1]}};
    auto fitted = fit_servo(current, points[0], points[1]);
    if (!fitted) return fitted.error();
    ServoCalibrationSection next = section_;
    next.servos[name] = mapping_of(*fitted);
    const CalibrationRecord record{.version = next.latest_version() + 1,
                                   .at = utc_now(),
                                   .joint = name,
                                   .references = points,
                                   .before = mapping_of(current),
                                   .after = mapping_of(*fitted)};
    next.history.push_back(record);
    const arm::ArmConfig after = calibrated_arm(nominal_, next);
    if (auto applied = apply_(after); !applied) return applied.error();
    if (auto saved = save_servo_calibration(config_file_, next); !saved) {
        (void)apply_(before);
        return saved.error();
    }
    section_ = std::move(next);
    discard(joint);
    return record;
}

}  // namespace armd::calibration
