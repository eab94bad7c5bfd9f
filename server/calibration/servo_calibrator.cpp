#include "calibration/servo_calibrator.hpp"

#include "calibration/reference_poses.hpp"

namespace armd::calibration {

ServoCalibrator::ServoCalibrator(device::Device& device, std::filesystem::path config_file, arm::ArmConfig nominal,
                                 ServoCalibrationSection saved, ApplyFn apply)
    : device_(device),
      config_file_(std::move(config_file)),
      nominal_(std::move(nominal)),
      section_(std::move(saved)),
      apply_(std::move(apply)) {}

Result<ReferencePoint> ServoCalibrator::record(int joint, int reference) {
    const auto& state = device_.state();
    const auto& config = nominal_.joints[static_cast<std::size_t>(joint)];
    const auto channel = static_cast<std::size_t>(config.channel);
    if (state.link != device::LinkState::ready) return make_error("link_down", "the board is not connected");
    if (state.pulses_us[channel] == 0)
        return make_error("servo_limp", "the " + config.name + " servo holds no position: jog it onto the pose first");
    if (state.moving[channel]) return make_error("motion_running", "the " + config.name + " is still moving");
    const double pulse = state.pulses_us[channel];
    recorded_[static_cast<std::size_t>(joint)][static_cast<std::size_t>(reference)] = pulse;
    return ReferencePoint{reference_poses(joint)[static_cast<std::size_t>(reference)].angle_rad, pulse};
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
                                   .at = std::chrono::time_point_cast<std::chrono::microseconds>(
                                       std::chrono::system_clock::now()),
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
