// The planned time of one sort cycle of the shipped arm (measure pose -> above the object ->
// descend -> grasp -> retreat -> above the bucket -> drop -> measure pose), power-aware against
// the paper's one-servo-at-a-time strategy and the speed-only lower bound, at the same speed caps.
// Goals (issue 5): at most 0.5x one-at-a-time and 1.25x the bound; exits 1 when one is not met
// that some plan could meet (the bound itself may be above 0.5x one-at-a-time).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "arm/config_loader.hpp"
#include "arm/inverse_kinematics.hpp"
#include "motion/joint_move.hpp"
#include "motion/pick_place.hpp"

#include "bench_cycle.hpp"

namespace {

using armd::bench::kBucket;
using armd::bench::kDown;
using armd::bench::kMeasureGrip;
using armd::bench::kObject;
using armd::bench::must;
using armd::motion::ArmState;
using armd::motion::MotionModel;
using armd::motion::MotionPlan;
using armd::motion::Strategy;

ArmState at(const MotionModel& m, const Eigen::Vector3d& p, const ArmState& near, double width) {
    const auto q = armd::arm::solve_ik(m.arm, armd::arm::Pose{p, kDown, 0.0}, near.q);
    return ArmState{must(q, "pose"), width};
}

struct Leg {
    const char* name;
    ArmState to;
};

}  // namespace

int main(int argc, char** argv) {
    const std::string file = argc > 1 ? argv[1] : ARMD_CONFIG_FILE;
    const auto arm = must(armd::arm::load_arm_config(file), "config");
    const MotionModel model = must(armd::motion::make_motion_model(arm, {}), "motion model");
    const double open = arm.gripper.calibration.open_width_m;

    ArmState start;
    start.q << 0.0, std::numbers::pi / 2.0, -std::numbers::pi / 2.0, 0.0, 0.0;   // all at 1500 us
    start.gripper_width_m = open;
    const ArmState measure = at(model, kMeasureGrip, start, open);
    Eigen::Vector3d above_p = kObject.object_top_m;
    above_p.z() += kObject.clearance_m;
    Eigen::Vector3d grasp_p = kObject.object_top_m;
    grasp_p.z() = kObject.grasp_height_m;
    const ArmState above = at(model, above_p, measure, open);
    const ArmState grasp = at(model, grasp_p, above, open);
    const ArmState bucket = at(model, kBucket, above, kObject.grip_width_m);
    const std::vector<Leg> legs{{"above object", above},
                                {"descend", grasp},
                                {"grasp", {grasp.q, kObject.grip_width_m}},
                                {"retreat", {above.q, kObject.grip_width_m}},
                                {"above bucket", bucket},
                                {"drop", {bucket.q, open}},
                                {"measure pose", measure}};

    // The power-aware cycle, as the sorting procedures will compose it.
    MotionPlan cycle = must(armd::motion::plan_pick(model, measure, kObject), "pick");
    armd::motion::append(cycle, must(armd::motion::plan_place(model, cycle.end,
                                                              {kBucket, 0.0, open, 0.0}),
                                     "place"));
    armd::motion::append(cycle, must(armd::motion::plan_joint_move(model, cycle.end, measure),
                                     "back"));

    std::printf("sort cycle of %s (speed margin %.0f %%, budget %d mA)\n\n", arm.name.c_str(),
                model.settings.speed_margin * 100.0, model.budget_ma);
    std::printf("%-14s %14s %14s\n", "leg", "one-at-a-time", "speed bound");
    double serial_s = 0.0, bound_s = 0.0;
    ArmState from = measure;
    for (const Leg& leg : legs) {
        const double s = must(armd::motion::plan_joint_move(model, from, leg.to, Strategy::one_at_a_time), leg.name).duration_s();
        const double b = must(armd::motion::plan_joint_move(model, from, leg.to, Strategy::unbounded), leg.name).duration_s();
        std::printf("%-14s %12.3f s %12.3f s\n", leg.name, s, b);
        serial_s += s;
        bound_s += b;
        from = leg.to;
    }
    const double aware_s = cycle.duration_s();
    const double first_s = must(armd::motion::plan_joint_move(model, start, measure), "start").duration_s();
    std::printf("\nstart -> measure pose (once, power-aware): %.3f s\n\n", first_s);
    std::printf("cycle time   power-aware   %.3f s  (%zu steps, planned peak %d mA)\n", aware_s,
                cycle.steps.size(), armd::motion::peak_draw_ma(model, cycle));
    std::printf("             one-at-a-time %.3f s\n", serial_s);
    std::printf("             speed bound   %.3f s\n", bound_s);
    const bool serial_met = aware_s / serial_s <= 0.5, bound_met = aware_s / bound_s <= 1.25;
    std::printf("ratio        power-aware / one-at-a-time = %.3f  (goal <= 0.5: %s)\n", aware_s / serial_s,
                serial_met ? "met" : "NOT met");
    std::printf("             power-aware / speed bound   = %.3f  (goal <= 1.25: %s)\n", aware_s / bound_s,
                bound_met ? "met" : "NOT met");
    // No plan beats the bound, so this caps what any strategy can reach against one-at-a-time:
    // a goal beyond it is reported, and fails the run only where some plan could meet it.
    const bool serial_reachable = bound_s / serial_s <= 0.5;
    std::printf("             speed bound / one-at-a-time = %.3f%s\n", bound_s / serial_s,
                serial_reachable ? "" : "  (the 0.5 goal is out of reach of any plan)");
    return bound_met && (serial_met || !serial_reachable) ? 0 : 1;
}
