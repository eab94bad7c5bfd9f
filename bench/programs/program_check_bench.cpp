// How long checking a program takes: 200 steps (50 rounds of a joint move along the base's
// swing, a straight line down to a pick height, the gripper and a wait) from the start pose,
// against three keep-out zones and the table, checked whole. The goal (issue 17) is under 20 ms;
// the program exits 1 when the median is over it, as the other benches do.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "arm/config_loader.hpp"
#include "bench_must.hpp"
#include "motion/channel_pulses.hpp"
#include "programs/program_check.hpp"

namespace {

using armd::bench::must;
using nlohmann::json;
using namespace armd;

constexpr double kGoalMs = 20.0;
constexpr int kRuns = 30;

json two_hundred_steps() {
    json steps = json::array();
    for (int i = 0; i < 50; ++i) {
        steps.push_back({{"move_joints", {{"angles_deg", {-60 + 2.4 * i, 60, -60, -45, 0}}}}});
        steps.push_back({{"move_pose", {{"x_mm", 180 + i % 5 * 5}, {"y_mm", 0}, {"z_mm", 120}, {"pitch_deg", -90}, {"path", "line"}}}});
        steps.push_back({{"gripper", {{"action", i % 2 ? "open" : "close"}}}});
        steps.push_back({{"wait", {{"duration_s", 0.1}}}});
    }
    return steps;
}

}  // namespace

int main() {
    const auto file = std::filesystem::path(ARMD_CONFIG_DIR) / "al5d.json";
    const auto arm = must(arm::load_arm_config(file), "arm config");
    const auto model = must(motion::make_motion_model(arm, {}), "motion model");
    auto config = must(sorting::load_sorting_config(file, arm), "sorting config");
    // A lamp behind the arm, a shelf to one side, a post beyond reach of the swing.
    config.keep_out.zones = {{"lamp", {-0.25, -0.05, 0.0}, {-0.15, 0.05, 0.40}},
                             {"shelf", {0.05, 0.36, 0.0}, {0.20, 0.46, 0.15}},
                             {"post", {0.45, -0.05, 0.0}, {0.49, 0.05, 0.30}}};
    const auto program = must(programs::parse_program({{"steps", two_hundred_steps()}}, "bench"), "program");
    const auto steps = programs::flatten(program);
    const motion::ArmState start{config.poses.start.q, config.poses.start.gripper_width_m};
    const programs::CheckStart from{start, must(motion::channel_pulses(arm, start), "pulses")};

    std::vector<double> ms;
    programs::ProgramCheck last;
    for (int run = 0; run < kRuns; ++run) {
        const auto t0 = std::chrono::steady_clock::now();
        last = programs::check_program(model, config, from, steps);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    if (last.failure) {
        std::fprintf(stderr, "step %s: %s: %s\n", last.failure->address.c_str(), last.failure->error.code.c_str(),
                     last.failure->error.message.c_str());
        return 1;
    }
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2];
    std::printf("program check: %zu steps, %.1f s of motion planned, peak %d mA of %d\n", last.steps.size(),
                last.duration_s, last.peak_ma, last.budget_ma);
    std::printf("  check time over %d runs: median %.2f ms, min %.2f ms, max %.2f ms (goal < %.0f ms)%s\n", kRuns,
                median, ms.front(), ms.back(), kGoalMs, median < kGoalMs ? "" : "  NOT MET");
    return median < kGoalMs ? 0 : 1;
}
