#include "motion_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "arm/config_loader.hpp"
#include "common/units.hpp"
#include "device/move_command.hpp"

namespace armd::motion::testing {

const arm::ArmConfig& shipped_arm() {
    static const arm::ArmConfig arm = [] {
        auto loaded = arm::load_arm_config(ARMD_CONFIG_FILE);
        if (!loaded.ok()) {
            ADD_FAILURE() << loaded.error().code << ": " << loaded.error().message;
            std::abort();
        }
        return loaded.value();
    }();
    return arm;
}

MotionModel shipped_model(const MotionSettings& settings) {
    auto model = make_motion_model(shipped_arm(), settings);
    if (!model.ok()) {
        ADD_FAILURE() << model.error().message;
        std::abort();
    }
    return model.value();
}

double deg(double degrees) { return degrees * kDeg; }

std::string wire_line(const MotionStep& step) {
    return device::move_command(step.targets, std::chrono::milliseconds(step.duration_ms));
}

ArmState neutral_state() {
    ArmState s;
    s.q << deg(0), deg(90), deg(-90), deg(0), deg(0);
    s.gripper_width_m = shipped_arm().gripper.calibration.open_width_m;
    return s;
}

namespace {

// The firmware's arithmetic, written out again here rather than borrowed from the library.
double group_seconds(const MotionStep& step, const ChannelPulses& now) {
    double ms = step.duration_ms;
    for (const arm::ServoTarget& t : step.targets) {
        if (t.speed_us_per_s == 0) continue;
        const double distance = std::abs(t.pulse_us - now[static_cast<std::size_t>(t.channel)]);
        ms = std::max(ms, std::ceil(distance * 1000.0 / t.speed_us_per_s));
    }
    return std::max(1.0, std::ceil(ms / 20.0)) * 0.020;
}

}  // namespace

Execution execute(const MotionModel& model, const MotionPlan& plan, const ChannelPulses& start,
                  const std::function<double()>& latency_s) {
    Execution run;
    run.end_pulses = start;
    std::array<double, arm::kChannelCount> stops_at{};   // when each channel's ramp ends
    double issued_s = 0.0;
    for (const MotionStep& step : plan.steps) {
        double ready_s = issued_s;
        for (int ch = 0; ch < arm::kChannelCount; ++ch) {
            if (step.after.test(static_cast<std::size_t>(ch))) {
                ready_s = std::max(ready_s, stops_at[static_cast<std::size_t>(ch)]);
            }
        }
        issued_s = ready_s + latency_s();
        const double duration_s = group_seconds(step, run.end_pulses);
        int draw_ma = 0;
        for (int ch = 0; ch < arm::kChannelCount; ++ch) {
            const auto i = static_cast<std::size_t>(ch);
            const bool moving = stops_at[i] > issued_s;
            const bool named = step.channels().test(i);
            if (named && moving) run.replaced_a_ramp = true;
            if (named) {
                for (const arm::ServoTarget& t : step.targets) {
                    if (t.channel != ch || t.pulse_us == run.end_pulses[i]) continue;
                    run.end_pulses[i] = t.pulse_us;
                    stops_at[i] = issued_s + duration_s;
                    draw_ma += model.channels[i].current_ma;
                }
            } else if (moving) {
                draw_ma += model.channels[i].current_ma;
            }
        }
        run.peak_ma = std::max(run.peak_ma, draw_ma);
        run.start_s.push_back(issued_s);
        run.step_finish_s.push_back(issued_s + duration_s);
        run.finish_s = std::max(run.finish_s, issued_s + duration_s);
    }
    return run;
}

}  // namespace armd::motion::testing
