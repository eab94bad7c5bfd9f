#pragma once
// A hobby servo as the arm uses it: what it can do (rated torque, speed, current) and how its
// pulse width maps to the joint angle it drives.
#include <string>

#include "common/result.hpp"

namespace armd::arm {

// The maker's figures at 6 V, kept in SI.
struct ServoSpec {
    std::string model;
    double rated_torque_nm = 0.0;
    double seconds_per_60deg = 0.0;   // no-load speed, as datasheets quote it
    double moving_current_a = 0.0;    // drawn while moving (the paper's table)
};

// Angular speed at no load, from the datasheet's "seconds per 60 degrees".
double servo_speed_rad_per_s(const ServoSpec& servo);

// pulse = neutral_us + direction * us_per_deg * (angle - neutral angle). Pulses outside
// [min_us, max_us] are refused, never clamped: a clamped pulse would put the joint somewhere the
// caller did not ask for.
struct ServoCalibration {
    double neutral_us = 1500.0;
    double neutral_rad = 0.0;   // joint angle at neutral_us
    double us_per_rad = 0.0;
    int direction = 1;          // +1: a longer pulse turns the joint the positive way
    double min_us = 600.0;
    double max_us = 2400.0;

    bool accepts(double pulse_us) const { return pulse_us >= min_us && pulse_us <= max_us; }
};

// Error codes: "pulse_out_of_range".
Result<double> pulse_for_angle(const ServoCalibration& cal, double angle_rad);
Result<double> angle_for_pulse(const ServoCalibration& cal, double pulse_us);

// The gripper is a servo whose "angle" is the jaw opening, linear between two taught pulses.
struct GripperCalibration {
    double open_us = 0.0;
    double closed_us = 0.0;
    double open_width_m = 0.0;
    double closed_width_m = 0.0;
    double min_us = 600.0;
    double max_us = 2400.0;
};

// Error codes: "width_out_of_range" (outside closed..open), "pulse_out_of_range".
Result<double> pulse_for_width(const GripperCalibration& cal, double width_m);
Result<double> width_for_pulse(const GripperCalibration& cal, double pulse_us);

}  // namespace armd::arm
