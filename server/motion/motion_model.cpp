#include "motion/motion_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/units.hpp"

namespace armd::motion {

namespace {

// The firmware reads S into 16 bits; a slower cap than the servo could manage is merely safe.
constexpr double kMaxWireSpeed_us_per_s = 65535.0;

Error invalid(const std::string& what) { return make_error("invalid_settings", what); }

int milliamps(double amperes) { return static_cast<int>(std::lround(amperes * 1000.0)); }

Result<ChannelLimits> channel_limits(const std::string& name, const arm::ServoSpec& servo,
                                     double us_per_rad, double margin) {
    if (!(servo.seconds_per_60deg > 0.0)) return invalid(name + ": servo speed must be > 0");
    const double cap = margin * arm::servo_speed_rad_per_s(servo) * std::abs(us_per_rad);
    // A cap that is whole in exact arithmetic (0.8 * 600 us / 0.16 s) must not lose 1 us/s to
    // floating-point rounding.
    const int speed = static_cast<int>(std::floor(std::min(cap, kMaxWireSpeed_us_per_s) + 1e-9));
    if (speed < 1) return invalid(name + ": speed cap below 1 us/s");
    return ChannelLimits{speed, milliamps(servo.moving_current_a)};
}

Status check_settings(const MotionSettings& s) {
    if (!(s.speed_margin > 0.0 && s.speed_margin <= 1.0)) {
        return invalid("speed_margin must be in (0, 1]");
    }
    if (!(s.waypoint_spacing_m > 0.0)) return invalid("waypoint_spacing_m must be > 0");
    if (!(s.line_tolerance_m > 0.0)) return invalid("line_tolerance_m must be > 0");
    if (!(s.gripper_us_per_deg > 0.0)) return invalid("gripper_us_per_deg must be > 0");
    if (s.budget_a && !(*s.budget_a >= 0.0)) return invalid("budget_a must be >= 0");
    return Ok{};
}

}  // namespace

Result<MotionModel> make_motion_model(const arm::ArmConfig& arm, const MotionSettings& settings) {
    if (const Status s = check_settings(settings); !s.ok()) return s.error();
    MotionModel model{arm, settings, {}, milliamps(settings.budget_a.value_or(arm.supply.budget_a))};
    for (const arm::JointConfig& j : arm.joints) {
        auto limits = channel_limits(j.name, j.servo, j.calibration.us_per_rad,
                                     settings.speed_margin);
        if (!limits.ok()) return limits.error();
        model.channels[static_cast<std::size_t>(j.channel)] = limits.value();
    }
    const double gripper_us_per_rad = settings.gripper_us_per_deg / kDeg;
    auto gripper = channel_limits("gripper", arm.gripper.servo, gripper_us_per_rad,
                                  settings.speed_margin);
    if (!gripper.ok()) return gripper.error();
    model.channels[static_cast<std::size_t>(arm.gripper.channel)] = gripper.value();
    return model;
}

int peak_draw_ma(const MotionModel& model, const MotionPlan& plan) {
    int peak = 0;
    for (const auto& at : plan.steps) {
        int draw = 0;
        for (const auto& step : plan.steps) {
            if (step.start_s > at.start_s + 1e-9 || step.finish_s <= at.start_s + 1e-9) continue;
            for (const auto& t : step.targets) draw += model.channels[static_cast<std::size_t>(t.channel)].current_ma;
        }
        peak = std::max(peak, draw);
    }
    return peak;
}

}  // namespace armd::motion
