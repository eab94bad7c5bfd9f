#pragma once
// The six servos as bodies: each turns toward its commanded pulse at the model's rated no-load
// speed (Hitec data at 6 V) and draws its moving current while it does. Without a pulse a servo
// goes limp and stays where it is (the arm's joints do not back-drive at these loads).
#include <array>

#include "arm/arm_config.hpp"

namespace armd::sim {

inline constexpr int kServoCount = 6;

struct ServoBody {
    double position_us = 1500.0;  // where the output shaft is, as the pulse that would hold it
    double commanded_us = 0.0;    // 0 = no pulse
    double speed_us_per_s = 0.0;
    double moving_current_a = 0.0;
    double stop_us = 0.0;         // an obstacle (a grasped object) the shaft cannot pass; 0 = none
    int stop_side = 0;            // +1: cannot go above stop_us, -1: below
    // The joint's end stops as built, as the pulses that would hold the shaft there: it stalls
    // at them. Wider than any pulse the board gives unless the unit says otherwise.
    double end_min_us = 0.0;
    double end_max_us = 1e9;

    // Whether it turned (or strained against a stop) in the last step: a servo tracking a slow
    // ramp draws its current in bursts, once per servo frame.
    bool moving() const { return moving_; }
    double current_a() const { return moving_ ? moving_current_a : 0.0; }
    void step(double dt_s);

private:
    bool moving_ = false;
};

class ServoBank {
public:
    explicit ServoBank(const arm::ArmConfig& arm);

    void command(int channel, double pulse_us) { servos_[static_cast<std::size_t>(channel)].commanded_us = pulse_us; }
    void step(double dt_s);

    ServoBody& servo(int channel) { return servos_[static_cast<std::size_t>(channel)]; }
    const ServoBody& servo(int channel) const { return servos_[static_cast<std::size_t>(channel)]; }
    double total_current_a() const;
    // Joint angles (chain order) from the shaft positions.
    arm::JointVector joint_angles(const arm::ArmConfig& arm) const;

private:
    std::array<ServoBody, kServoCount> servos_{};
};

}  // namespace armd::sim
