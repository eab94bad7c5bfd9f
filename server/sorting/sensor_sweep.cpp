#include "sorting/sensor_sweep.hpp"

#include <cmath>

#include "arm/kinematics.hpp"
#include "motion/cartesian_path.hpp"

namespace armd::sorting {
namespace {

using boost::asio::awaitable;

constexpr double kFineStepM = 0.005;
constexpr double kCoarseStepM = 0.010;
constexpr double kNearestM = 0.040;
constexpr double kFineUntilM = 0.180;  // past the baseline and the re-measure's rise above it
constexpr double kFarthestM = 0.400;
constexpr std::size_t kMinStops = 6;

// The distances tried, nearest first.
std::vector<double> candidate_distances() {
    std::vector<double> out;
    for (double d = kNearestM; d <= kFineUntilM + 1e-9; d += kFineStepM) out.push_back(d);
    for (double d = kFineUntilM + kCoarseStepM; d <= kFarthestM + 1e-9; d += kCoarseStepM) out.push_back(d);
    return out;
}

double distance_to_table(const arm::ArmConfig& arm, const arm::JointVector& q) {
    const arm::Ray ray = arm::sensor_ray(arm, q);
    return (arm.geometry.table_z_m - ray.origin_m.z()) / ray.direction.z();
}

std::uint32_t latest_board_ms(const device::Device& device) {
    const auto latest = device.state().ir.latest(1);
    return latest.empty() ? 0 : latest.front().board_time_ms;
}

}  // namespace

Result<std::vector<SweepStop>> plan_sensor_sweep(const motion::MotionModel& model, const TaughtPose& measure) {
    const auto& arm = model.arm;
    const arm::Pose at_measure = arm::grip_pose(arm.geometry, measure.q);
    const arm::Ray ray = arm::sensor_ray(arm, measure.q);
    const double measure_distance = distance_to_table(arm, measure.q);
    const motion::ArmState from{measure.q, measure.gripper_width_m};
    // The lowest the grip point goes in any pick, so the jaws' tips stay off the table.
    const double lowest_grip_z = arm.geometry.table_z_m + 0.008;
    std::vector<SweepStop> stops;
    for (const double d : candidate_distances()) {
        arm::Pose grip = at_measure;
        grip.position_m.z() -= (d - measure_distance) * ray.direction.z();
        if (grip.position_m.z() < lowest_grip_z) continue;
        // The sweep runs the whole line: a stop counts only when the line from the measure pose
        // to it can be run (its IK, the joints' limits, the pulse range, the ramps).
        if (!motion::plan_straight_line(model, from, grip)) continue;
        stops.push_back({grip, d});
    }
    if (stops.size() < kMinStops)
        return make_error("sweep_too_short", "from the measure pose the arm reaches only " + std::to_string(stops.size()) +
                                                 " of the sweep's heights; a sweep needs 6");
    return stops;
}

awaitable<Result<SweepResult>> run_sensor_sweep(
    SortContext context, const std::vector<SweepStop>& stops,
    const std::function<void(const sensor::SweepPoint&, std::size_t, std::size_t)>& on_point) {
    SortCycle cycle(context);
    if (auto at = co_await cycle.go_to_measure_pose(); !at) co_return at.error();
    const std::uint32_t started_ms = latest_board_ms(context.device);
    const auto& measurement = context.config.settings.measurement;
    const auto count = static_cast<std::size_t>(measurement.settle_samples + measurement.samples);
    const auto timeout = std::chrono::milliseconds(2000 + 200 * static_cast<long>(count));
    SweepResult result;
    for (const auto& stop : stops) {
        if (auto moved = co_await cycle.move_straight(stop.grip, "sensor sweep"); !moved) co_return moved.error();
        auto samples = co_await context.device.wait_ir_samples(count, timeout);
        if (context.claim.token.cancelled()) co_return *context.claim.token.cancelled();
        if (!samples) co_return samples.error();
        const auto kept = std::span(*samples).subspan(static_cast<std::size_t>(measurement.settle_samples));
        const Reading reading = summarize(kept, context.sensor, measurement);
        // The distance the arm stands at now, planned to the stop within the IK's tolerance.
        result.points.push_back({distance_to_table(context.model.arm, cycle.arm_state().q), reading.volts});
        on_point(result.points.back(), result.points.size() - 1, stops.size());
    }
    if (auto back = co_await cycle.return_to_measure_pose(); !back) co_return back.error();
    result.arm_time_s = (latest_board_ms(context.device) - started_ms) / 1000.0;
    co_return result;
}

}  // namespace armd::sorting
