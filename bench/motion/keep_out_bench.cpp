// What the keep-out guard costs: the sort cycle's planned time as it runs guarded (the table
// only, then a zone beside the bucket's path), how many of its plans had to run as lag-free
// waves, and how long checking a plan of about 200 steps takes against three zones (goal of
// issue 17: under 20 ms).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "arm/config_loader.hpp"
#include "arm/inverse_kinematics.hpp"
#include "motion/channel_pulses.hpp"
#include "motion/joint_move.hpp"
#include "motion/keep_out_path.hpp"
#include "motion/pick_place.hpp"

#include "bench_cycle.hpp"

namespace {

using armd::bench::kBucket;
using armd::bench::kDown;
using armd::bench::kMeasureGrip;
using armd::bench::kObject;
using armd::bench::must;
using armd::motion::ArmState;
using armd::motion::KeepOut;
using armd::motion::MotionModel;
using armd::motion::MotionPlan;

armd::motion::BoardPulses pulses_of(const MotionModel& m, const ArmState& s) {
    return must(armd::motion::channel_pulses(m.arm, s), "pulses");
}

struct Guarded {
    double planned_s = 0.0;
    double guarded_s = 0.0;
    int plans = 0;
    int regrouped = 0;
};

// The cycle's three plans as the sorting procedures hand them to the executor, each guarded
// from where the previous one left the arm.
Guarded guarded_cycle(const MotionModel& m, const KeepOut& k, const ArmState& measure) {
    const double open = m.arm.gripper.calibration.open_width_m;
    const MotionPlan pick = must(armd::motion::plan_pick(m, measure, kObject), "pick");
    const MotionPlan place = must(armd::motion::plan_place(m, pick.end, {kBucket, 0.0, open, 0.0}), "place");
    const MotionPlan back = must(armd::motion::plan_joint_move(m, place.end, measure), "back");
    Guarded g;
    ArmState from = measure;
    for (const MotionPlan* plan : {&pick, &place, &back}) {
        const MotionPlan run = must(armd::motion::guard_plan(m.arm, k, pulses_of(m, from), *plan), "guarded cycle");
        g.planned_s += plan->duration_s();
        g.guarded_s += run.duration_s();
        g.plans += 1;
        g.regrouped += run.steps.size() != plan->steps.size() || run.duration_s() > plan->duration_s() + 1e-9;
        from = plan->end;
    }
    return g;
}

void print(const char* what, const Guarded& g) {
    std::printf("%-38s planned %.3f s, guarded %.3f s (%+.1f %%), %d of %d plans as waves\n", what, g.planned_s,
                g.guarded_s, 100.0 * (g.guarded_s / g.planned_s - 1.0), g.regrouped, g.plans);
}

// About 200 steps: joint moves between random poses around the upright one, the forearm level
// above the table, appended: a program of pick-and-place-like moves that passes the zones.
MotionPlan long_plan(const MotionModel& m, const ArmState& from, std::mt19937& rng) {
    constexpr double kDeg = std::numbers::pi / 180.0;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    MotionPlan plan = armd::motion::hold_at(from);
    while (plan.steps.size() < 200) {
        ArmState to = plan.end;
        to.q[0] = 80 * kDeg * u(rng);
        to.q[1] = (90 + 15 * u(rng)) * kDeg;
        to.q[2] = (-90 + 15 * u(rng)) * kDeg;
        to.q[3] = 20 * kDeg * u(rng);
        auto move = armd::motion::plan_joint_move(m, plan.end, to);
        if (move) armd::motion::append(plan, std::move(*move));
    }
    return plan;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string file = argc > 1 ? argv[1] : ARMD_CONFIG_FILE;
    const auto arm = must(armd::arm::load_arm_config(file), "config");
    const MotionModel model = must(armd::motion::make_motion_model(arm, {}), "motion model");
    ArmState start;
    start.q << 0.0, std::numbers::pi / 2.0, -std::numbers::pi / 2.0, 0.0, 0.0;
    start.gripper_width_m = arm.gripper.calibration.open_width_m;
    const ArmState measure{must(armd::arm::solve_ik(arm, armd::arm::Pose{kMeasureGrip, kDown, 0.0}, start.q), "measure"),
                           start.gripper_width_m};

    KeepOut table_only;
    KeepOut beside_bucket = table_only;
    beside_bucket.zones = {{"post", {0.17, 0.17, 0.0}, {0.20, 0.20, 0.15}}};
    std::printf("keep-out guard on the sort cycle of %s (margin %.0f mm)\n\n", arm.name.c_str(), table_only.margin_m * 1000);
    print("the table only", guarded_cycle(model, table_only, measure));
    print("a post between the area and the bucket", guarded_cycle(model, beside_bucket, measure));

    KeepOut three = table_only;
    three.zones = {{"post", {0.10, 0.10, 0.0}, {0.13, 0.13, 0.08}},
                   {"camera", {0.34, -0.20, 0.0}, {0.39, -0.15, 0.40}},
                   {"shelf", {-0.20, -0.35, 0.0}, {0.20, -0.30, 0.05}}};
    std::mt19937 rng(5);
    const MotionPlan plan = long_plan(model, start, rng);
    const auto from = pulses_of(model, start);
    std::vector<double> ms;
    std::string form;
    for (int run = 0; run < 25; ++run) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto guarded = armd::motion::guard_plan(model.arm, three, from, plan);
        const auto t1 = std::chrono::steady_clock::now();
        form = !guarded.ok() ? "refused: " + guarded.error().message
               : guarded->steps.size() == plan.steps.size() ? "let through as planned"
                                                             : "let through as " + std::to_string(guarded->steps.size()) + " waves";
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::ranges::sort(ms);
    const double median = ms[ms.size() / 2];
    std::printf("\nchecking a %zu-step plan (%.1f s of motion) against three zones and the table: median %.2f ms, "
                "max %.2f ms over %zu runs (%s; goal < 20 ms: %s)\n",
                plan.steps.size(), plan.duration_s(), median, ms.back(), ms.size(), form.c_str(),
                median < 20.0 ? "met" : "NOT met");
    return median < 20.0 ? 0 : 1;
}
