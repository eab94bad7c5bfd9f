#include <cmath>
#include "sorting/sort_cycle.hpp"

#include "arm/kinematics.hpp"
#include "motion/cartesian_path.hpp"
#include "motion/joint_move.hpp"
#include "motion/pick_place.hpp"
#include "sorting/classifier.hpp"
#include "sorting/sensor_reading.hpp"

namespace armd::sorting {
namespace {

using boost::asio::awaitable;

std::string mm(double m) { return std::to_string(static_cast<int>(std::lround(m * 1000))) + " mm"; }

// Where the sensor's axis meets the work surface: the sorting area's centre as the arm sees it.
Eigen::Vector3d sensor_hit(const arm::ArmConfig& arm, const arm::JointVector& q) {
    const arm::Ray ray = arm::sensor_ray(arm, q);
    const double t = (arm.geometry.table_z_m - ray.origin_m.z()) / ray.direction.z();
    return ray.origin_m + t * ray.direction;
}

// The stuck window counts samples of a 10-bit converter, whose counts the sensor's ripple keeps
// moving. An SSC-32U's 8-bit counts are four times as coarse, so the ripple leaves a live sensor
// on one count far more often, and the window is four times as long (docs/device.md).
int stuck_window(const SortContext& context) {
    return context.config.settings.measurement.stuck_window * device::ir_count_span(context.device.board_kind());
}

}  // namespace

SortCycle::SortCycle(SortContext context) : ctx_(context), watch_(stuck_window(context)) {}

awaitable<Status> SortCycle::run(Result<motion::MotionPlan> plan, const char* what) {
    if (!plan) co_return make_error(plan.error().code, std::string(what) + ": " + plan.error().message);
    auto report = co_await ctx_.motion.run(ctx_.claim, *plan);
    if (!report) co_return make_error(report.error().code, std::string(what) + ": " + report.error().message);
    state_ = plan->end;
    for (const int raw : report->ir_raw) {
        if (watch_.moving_sample(raw))
            co_return make_error("sensor_stuck", "the IR sensor is stuck: it read " + std::to_string(raw) + " for " +
                                                     std::to_string(stuck_window(ctx_)) +
                                                     " samples in a row while the arm moved");
    }
    co_return Ok{};
}

awaitable<Status> SortCycle::move_unknown_channels() {
    auto first = ctx_.motion.first_moves(pose_state(ctx_.config.poses.start));
    if (!first) co_return first.error();
    if (first->steps.empty()) co_return Ok{};
    co_return co_await run(std::move(*first), "first move of uncommanded servos");
}

Status SortCycle::sync_with_device() {
    auto now = ctx_.motion.current();
    if (!now) return now.error();
    state_ = *now;
    return Ok{};
}

awaitable<Status> SortCycle::go_to_measure_pose() {
    if (auto fault = device_fault(ctx_.device.state())) co_return *fault;
    if (auto first = co_await move_unknown_channels(); !first) co_return first;
    if (auto synced = sync_with_device(); !synced) co_return synced;
    if (auto home = co_await run(motion::plan_joint_move(ctx_.model, state_, pose_state(ctx_.config.poses.start)),
                                 "to the start pose");
        !home)
        co_return home;
    co_return co_await return_to_measure_pose();
}

awaitable<Result<Look>> SortCycle::look() {
    const auto& settings = ctx_.config.settings;
    auto low = co_await take_reading(ctx_.device, ctx_.claim.token, ctx_.sensor, settings.measurement);
    if (!low) co_return low.error();
    Look look{*low, std::nullopt};
    if (!occupied(*low, settings.thresholds)) co_return look;
    ObjectReading object{*low, low->distance.distance_m, 0.0, store::HeightClass::unknown, false, {}};
    if (low->ambiguous()) {
        arm::Pose up = arm::grip_pose(ctx_.model.arm.geometry, state_.q);
        up.position_m.z() += settings.measurement.raise_m;
        if (auto raised = co_await run(motion::plan_straight_line(ctx_.model, state_, up), "raise to re-measure");
            !raised)
            co_return raised.error();
        auto high = co_await take_reading(ctx_.device, ctx_.claim.token, ctx_.sensor, settings.measurement);
        if (!high) co_return high.error();
        object.reading = *high;
        object.raised = true;
        const auto resolved = resolve_ambiguous(*low, *high, settings.measurement.raise_m, ctx_.sensor,
                                                settings.measurement.consistency_v);
        if (!resolved) {
            object.flagged = "ambiguous reading: " + mm(low->distance.distance_m) + " on the far branch, and " +
                             mm(high->distance.distance_m) + " from " + mm(settings.measurement.raise_m) +
                             " higher does not agree with it";
            look.object = object;
            co_return look;
        }
        object.distance_m = *resolved;
    }
    object.height_m = settings.thresholds.baseline_m - object.distance_m;
    object.height_class = classify(object.distance_m, settings.thresholds);
    look.object = object;
    co_return look;
}

awaitable<Status> SortCycle::move_straight(const arm::Pose& to, const char* what) {
    co_return co_await run(motion::plan_straight_line(ctx_.model, state_, to), what);
}

double SortCycle::grasp_height(double object_height_m) const {
    const auto& c = ctx_.config.settings.clearances;
    return std::min(object_height_m, std::max(c.min_grasp_height_m, c.grasp_fraction * object_height_m));
}

awaitable<Status> SortCycle::pick(const ObjectReading& object) {
    const auto& c = ctx_.config.settings.clearances;
    Eigen::Vector3d top = sensor_hit(ctx_.model.arm, ctx_.config.poses.measure.q);
    top.z() += object.height_m;
    const motion::PickTarget target{top, grasp_height(object.height_m), c.approach_m, c.grip_width_m, 0.0};
    co_return co_await run(motion::plan_pick(ctx_.model, state_, target), "pick");
}

awaitable<Result<bool>> SortCycle::area_cleared() {
    const motion::ArmState measure{ctx_.config.poses.measure.q, state_.gripper_width_m};
    if (auto moved = co_await run(motion::plan_joint_move(ctx_.model, state_, measure), "to the measure pose");
        !moved)
        co_return moved.error();
    auto reading = co_await take_reading(ctx_.device, ctx_.claim.token, ctx_.sensor, ctx_.config.settings.measurement);
    if (!reading) co_return reading.error();
    co_return !occupied(*reading, ctx_.config.settings.thresholds);
}

motion::PlaceTarget SortCycle::place_target(const Destination& destination, double object_height_m) const {
    const auto& c = ctx_.config.settings.clearances;
    motion::PlaceTarget target{destination.point_m, 0.0, ctx_.model.arm.gripper.calibration.open_width_m, 0.0};
    if (destination.is_slot) {
        target.release_m.z() = ctx_.model.arm.geometry.table_z_m + c.release_lift_m + grasp_height(object_height_m);
        target.clearance_m = c.place_m;
    }
    return target;
}

awaitable<Status> SortCycle::lower(const Destination& destination, double object_height_m) {
    co_return co_await run(motion::plan_lower(ctx_.model, state_, place_target(destination, object_height_m)),
                           "place");
}

awaitable<Status> SortCycle::let_go(const Destination& destination, double object_height_m) {
    co_return co_await run(motion::plan_let_go(ctx_.model, state_, place_target(destination, object_height_m)),
                           "release");
}

Destination SortCycle::sorting_area() const {
    return {"sorting_area", sensor_hit(ctx_.model.arm, ctx_.config.poses.measure.q), true};
}

awaitable<Status> SortCycle::release_here(bool is_slot) {
    motion::PlaceTarget target{arm::grip_pose(ctx_.model.arm.geometry, state_.q).position_m, 0.0,
                               ctx_.model.arm.gripper.calibration.open_width_m, 0.0};
    if (is_slot) target.clearance_m = ctx_.config.settings.clearances.place_m;
    co_return co_await run(motion::plan_let_go(ctx_.model, state_, target), "release");
}

awaitable<Status> SortCycle::return_to_measure_pose() {
    co_return co_await run(motion::plan_joint_move(ctx_.model, state_, pose_state(ctx_.config.poses.measure)),
                           "to the measure pose");
}

}  // namespace armd::sorting
