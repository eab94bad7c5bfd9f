#include "sim/servo_bank.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace armd::sim {
namespace {

// A standard Hitec servo turns 180 degrees over 600..2400 us.
constexpr double kGripperUsPerRad = 1800.0 / std::numbers::pi;
constexpr double kSettledUs = 0.5;

double limited_target(const ServoBody& s) {
    const double travel = std::clamp(s.commanded_us, s.end_min_us, s.end_max_us);
    if (s.stop_side > 0) return std::min(travel, s.stop_us);
    if (s.stop_side < 0) return std::max(travel, s.stop_us);
    return travel;
}

}  // namespace

void ServoBody::step(double dt_s) {
    moving_ = false;
    if (commanded_us == 0.0) return;
    const double target = limited_target(*this);
    const double max_step = speed_us_per_s * dt_s;
    const double delta = std::clamp(target - position_us, -max_step, max_step);
    position_us += delta;
    // Pressing on an obstacle or an end stop counts: a stalled servo draws at least its moving
    // current.
    const bool stalled = std::abs(commanded_us - target) > kSettledUs;
    moving_ = std::abs(delta) > 1e-9 || stalled;
}

ServoBank::ServoBank(const arm::ArmConfig& arm) {
    for (const auto& joint : arm.joints) {
        auto& s = servo(joint.channel);
        s.position_us = joint.calibration.neutral_us;
        s.speed_us_per_s = arm::servo_speed_rad_per_s(joint.servo) * joint.calibration.us_per_rad;
        s.moving_current_a = joint.servo.moving_current_a;
    }
    auto& g = servo(arm.gripper.channel);
    g.position_us = arm.gripper.calibration.open_us;
    g.speed_us_per_s = arm::servo_speed_rad_per_s(arm.gripper.servo) * kGripperUsPerRad;
    g.moving_current_a = arm.gripper.servo.moving_current_a;
}

void ServoBank::step(double dt_s) {
    for (auto& s : servos_) s.step(dt_s);
}

double ServoBank::total_current_a() const {
    double total = 0.0;
    for (const auto& s : servos_) total += s.current_a();
    return total;
}

arm::JointVector ServoBank::joint_angles(const arm::ArmConfig& arm) const {
    arm::JointVector q;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& joint = arm.joints[static_cast<std::size_t>(i)];
        const auto& cal = joint.calibration;
        // The calibration's inverse without its range check: the shaft is where it is.
        q[i] = cal.neutral_rad + (servo(joint.channel).position_us - cal.neutral_us) / (cal.direction * cal.us_per_rad);
    }
    return q;
}

}  // namespace armd::sim
