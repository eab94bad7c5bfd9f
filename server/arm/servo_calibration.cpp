#include "arm/servo_calibration.hpp"

#include <algorithm>
#include <numbers>

namespace armd::arm {

namespace {

Error pulse_error(const char* what, double pulse_us, double min_us, double max_us) {
    return make_error("pulse_out_of_range", std::string(what) + " needs " +
                                                std::to_string(pulse_us) + " us, outside " +
                                                std::to_string(min_us) + ".." +
                                                std::to_string(max_us) + " us");
}

}  // namespace

double servo_speed_rad_per_s(const ServoSpec& servo) {
    return (std::numbers::pi / 3.0) / servo.seconds_per_60deg;
}

Result<double> pulse_for_angle(const ServoCalibration& cal, double angle_rad) {
    const double pulse =
        cal.neutral_us + cal.direction * cal.us_per_rad * (angle_rad - cal.neutral_rad);
    if (!cal.accepts(pulse)) return pulse_error("angle", pulse, cal.min_us, cal.max_us);
    return pulse;
}

Result<double> angle_for_pulse(const ServoCalibration& cal, double pulse_us) {
    if (!cal.accepts(pulse_us)) return pulse_error("pulse", pulse_us, cal.min_us, cal.max_us);
    return cal.neutral_rad + (pulse_us - cal.neutral_us) / (cal.direction * cal.us_per_rad);
}

Result<double> pulse_for_width(const GripperCalibration& cal, double width_m) {
    const double lo = std::min(cal.closed_width_m, cal.open_width_m);
    const double hi = std::max(cal.closed_width_m, cal.open_width_m);
    if (width_m < lo || width_m > hi) {
        return make_error("width_out_of_range", "gripper width " +
                                                    std::to_string(width_m * 1000.0) +
                                                    " mm is outside its closed..open range");
    }
    const double t = (width_m - cal.closed_width_m) / (cal.open_width_m - cal.closed_width_m);
    return cal.closed_us + t * (cal.open_us - cal.closed_us);
}

Result<double> width_for_pulse(const GripperCalibration& cal, double pulse_us) {
    if (pulse_us < cal.min_us || pulse_us > cal.max_us) {
        return pulse_error("gripper pulse", pulse_us, cal.min_us, cal.max_us);
    }
    const double t = (pulse_us - cal.closed_us) / (cal.open_us - cal.closed_us);
    // Past the taught open/closed pulses the jaws are at their mechanical stop.
    const double width = cal.closed_width_m + t * (cal.open_width_m - cal.closed_width_m);
    return std::clamp(width, std::min(cal.closed_width_m, cal.open_width_m),
                      std::max(cal.closed_width_m, cal.open_width_m));
}

}  // namespace armd::arm
