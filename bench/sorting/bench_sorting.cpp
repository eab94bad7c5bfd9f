// Sorting cycle time per object in the simulator (simulated seconds, from the first IR sample of
// an object's reading to the arm back at the measure pose), mode 2 on config/scenarios/default.json
// (short and tall objects in turn), beside the same cycle's legs planned the paper's way (one
// servo at a time) and with every servo at once regardless of the supply (the speed-only lower
// bound), at the same speed caps. Goals (issue 5): <= 0.5x one-at-a-time, <= 1.25x the bound;
// exits 1 when one is not met that some plan could meet (the bound may be above 0.5x one-at-a-time).
#include <algorithm>
#include <cstdio>
#include <numbers>

#include "arm/inverse_kinematics.hpp"
#include "arm/kinematics.hpp"
#include "motion/joint_move.hpp"
#include "sort_run.hpp"

#include "bench_must.hpp"

namespace {

using namespace armd;
using motion::ArmState;
using motion::Strategy;
using bench::must;

constexpr double kTimeFactor = 4.0;

ArmState down_at(const arm::ArmConfig& arm, Eigen::Vector3d p, const ArmState& near, double width) {
    return {must(arm::solve_ik(arm, arm::Pose{p, -std::numbers::pi / 2, 0.0}, near.q), "pose"), width};
}

struct Legs {
    double serial_s = 0.0;
    double bound_s = 0.0;
};

// The arm states a sort cycle passes through for an object of this height (as SortCycle moves),
// each leg planned with both references.
Legs reference_legs(const motion::MotionModel& model, const sorting::SortingConfig& config, double height_m,
                    const Eigen::Vector3d& bucket) {
    const auto& arm = model.arm;
    const auto& c = config.settings.clearances;
    const double open = arm.gripper.calibration.open_width_m;
    const ArmState measure{config.poses.measure.q, open};
    const arm::Ray ray = arm::sensor_ray(arm, measure.q);
    Eigen::Vector3d top = ray.origin_m + (arm.geometry.table_z_m - ray.origin_m.z()) / ray.direction.z() * ray.direction;
    top.z() += height_m;
    const double grasp = std::min(height_m, std::max(c.min_grasp_height_m, c.grasp_fraction * height_m));
    std::vector<ArmState> states{measure};
    const bool ambiguous = config.settings.thresholds.baseline_m - height_m < 0.100;
    if (ambiguous) {
        Eigen::Vector3d up = arm::grip_frame(arm.geometry, measure.q).translation();
        up.z() += config.settings.measurement.raise_m;
        states.push_back(down_at(arm, up, measure, open));
    }
    const ArmState above = down_at(arm, top + Eigen::Vector3d(0, 0, c.approach_m), states.back(), open);
    const ArmState at = down_at(arm, {top.x(), top.y(), grasp}, above, open);
    states.insert(states.end(), {above, at, {at.q, c.grip_width_m}, {above.q, c.grip_width_m},
                                 {measure.q, c.grip_width_m}});
    const ArmState drop = down_at(arm, bucket, states.back(), c.grip_width_m);
    states.insert(states.end(), {drop, {drop.q, open}, measure});
    Legs legs;
    for (std::size_t i = 1; i < states.size(); ++i) {
        legs.serial_s += must(motion::plan_joint_move(model, states[i - 1], states[i], Strategy::one_at_a_time), "leg")
                             .duration_s();
        legs.bound_s +=
            must(motion::plan_joint_move(model, states[i - 1], states[i], Strategy::unbounded), "leg").duration_s();
    }
    return legs;
}

}  // namespace

int main() {
    const auto bench = bench::load_sort_bench();
    const auto& arm = bench.arm;
    const auto& sensor = bench.sensor;
    const auto& config = bench.config;
    const auto& model = bench.model;
    const auto& scenario = bench.scenario;
    bench::SortRunOptions options;
    options.time_factor = kTimeFactor;
    options.report_ms = 20;  // the moving flags' latency is part of every leg
    options.objects = static_cast<int>(scenario.objects.size()) * 2;
    const auto rows = bench::run_sort(bench, options).rows;

    const Eigen::Vector3d left = arm::grip_frame(arm.geometry, config.poses.bucket_left.q).translation();
    const Eigen::Vector3d right = arm::grip_frame(arm.geometry, config.poses.bucket_right.q).translation();
    const auto& m = config.settings.measurement;
    const double reading_s = (m.settle_samples + m.samples) * sensor.update_period_s;
    std::printf("sort cycle, mode 2, %s\n%s, speed margin %.0f %%, budget %d mA, status report %d ms, "
                "time factor %.0f\n\n",
                scenario.name.c_str(), arm.name.c_str(), model.settings.speed_margin * 100, model.budget_ma,
                *options.report_ms, kTimeFactor);
    std::printf("%-8s %6s %12s %14s %12s %10s %10s\n", "object", "n", "simulated", "one-at-a-time", "speed bound",
                "/ serial", "/ bound");
    double sim_total = 0, serial_total = 0, bound_total = 0;
    int n_total = 0;
    for (const auto& spec : scenario.objects) {
        double sum = 0;
        int n = 0;
        for (const auto& row : rows) {
            // Each row to the scenario object whose height is nearest its measured one.
            const auto nearest = std::ranges::min_element(scenario.objects, {}, [&](const sim::ObjectSpec& o) {
                return std::abs(o.height_m - row.height_m);
            });
            if (&*nearest == &spec) {
                sum += row.cycle_time_s;
                ++n;
            }
        }
        const bool tall = config.settings.thresholds.baseline_m - spec.height_m < config.settings.thresholds.tall_below_m;
        const int readings = tall ? 3 : 2;  // the reading, the higher one when ambiguous, the check after the pick
        const Legs legs = reference_legs(model, config, spec.height_m, tall ? right : left);
        const double serial = legs.serial_s + readings * reading_s;
        const double bound = legs.bound_s + readings * reading_s;
        const double simulated = sum / n;
        std::printf("%-8.0f %6d %10.3f s %12.3f s %10.3f s %10.3f %10.3f\n", spec.height_m * 1000, n, simulated, serial,
                    bound, simulated / serial, simulated / bound);
        std::printf("%-8s %6s %12s %12.3f s %10.3f s %10s %10s   (motion alone)\n", "", "", "", legs.serial_s,
                    legs.bound_s, "", "");
        sim_total += sum;
        n_total += n;
        serial_total += serial * n;
        bound_total += bound * n;
    }
    std::printf("\nall %d objects: simulated %.3f s per object; one-at-a-time %.3f s; bound %.3f s\n", n_total,
                sim_total / n_total, serial_total / n_total, bound_total / n_total);
    const bool serial_met = sim_total / serial_total <= 0.5, bound_met = sim_total / bound_total <= 1.25;
    std::printf("ratio to one-at-a-time %.3f (goal <= 0.5: %s), to the bound %.3f (goal <= 1.25: %s)\n",
                sim_total / serial_total, serial_met ? "met" : "NOT met", sim_total / bound_total,
                bound_met ? "met" : "NOT met");
    std::printf("each reference includes the same IR readings: %.3f s each (%d samples at %.1f ms)\n", reading_s,
                m.settle_samples + m.samples, sensor.update_period_s * 1000);
    // No plan beats the bound: a goal beyond it fails the run only where some plan could meet it.
    const bool serial_reachable = bound_total / serial_total <= 0.5;
    return bound_met && (serial_met || !serial_reachable) ? 0 : 1;
}
