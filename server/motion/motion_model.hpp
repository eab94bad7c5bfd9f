#pragma once
// What planning needs from the arm config, derived once: each channel's speed cap on the wire
// (µs/s) and moving current (mA), and the supply budget, in the integer units the firmware counts.
#include <array>
#include <optional>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"
#include "common/result.hpp"
#include "motion/motion_plan.hpp"

namespace armd::motion {

struct MotionSettings {
    // Fraction of the datasheet's no-load speed the firmware's ramp may ask for: a loaded servo is
    // slower, and a ramp it cannot follow leaves it lagging after the moving flag has cleared.
    double speed_margin = 0.8;
    // The supply budget; the config's supply when not given.
    std::optional<double> budget_a;
    // Longest straight-line step between two synchronised waypoints of a Cartesian move.
    double waypoint_spacing_m = 0.010;
    // How far the grip point may stray from a Cartesian line (the firmware ramps each joint
    // linearly, so the grip point bows off the line between waypoints, and whole-µs pulses alone
    // can put it up to about 0.6 mm off at full stretch).
    double line_tolerance_m = 0.001;
    // The gripper's calibration maps pulse to jaw width, not to horn angle, so its speed in µs/s
    // needs the servo's own scale: Hitec servos turn about 0.1° per µs, as the joints' 10 µs/° do.
    double gripper_us_per_deg = 10.0;
};

struct ChannelLimits {
    int speed_us_per_s = 0;   // the S the firmware is given for a move at full speed
    int current_ma = 0;       // drawn while moving
};

struct MotionModel {
    arm::ArmConfig arm;
    MotionSettings settings;
    std::array<ChannelLimits, arm::kChannelCount> channels{};   // by board channel
    int budget_ma = 0;
};

// Error code "invalid_settings" (margin outside (0, 1], spacing or tolerance not positive, a
// negative budget, a servo without a speed, a speed cap below 1 µs/s).
Result<MotionModel> make_motion_model(const arm::ArmConfig& arm, const MotionSettings& settings);

// The most the plan's channels draw together, as planned (mA): the draw only rises where a step
// starts, so it is the largest sum over the steps still running at some step's start.
int peak_draw_ma(const MotionModel& model, const MotionPlan& plan);

}  // namespace armd::motion
