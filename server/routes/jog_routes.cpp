// POST /api/jog, /api/jog/continuous, /api/jog/keepalive, /api/jog/stop, /api/jog/cartesian.
#include <chrono>
#include <cmath>

#include "arm/kinematics.hpp"
#include "common/units.hpp"
#include "routes/body.hpp"
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/joint_names.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

const json kJoint = {{"type", "string"}, {"enum", {"base", "shoulder", "elbow", "wrist", "wrist_rotate", "gripper"}}};
const json kJogSchema = {{"type", "object"},
                         {"required", {"joint"}},
                         {"properties",
                          {{"joint", kJoint},
                           {"step_deg", {{"type", "number"}}},
                           {"target_deg", {{"type", "number"}}},
                           {"step_mm", {{"type", "number"}, {"description", "gripper only"}}},
                           {"target_mm", {{"type", "number"}, {"description", "gripper only"}}}}}};
const json kContinuousSchema = {
    {"type", "object"},
    {"required", {"joint", "direction"}},
    {"properties", {{"joint", kJoint}, {"direction", {{"enum", {1, -1}}}}, {"speed_deg_s", {{"type", "number"}}}}}};
const json kCartesianSchema = {{"type", "object"},
                               {"properties",
                                {{"dx_mm", {{"type", "number"}}},
                                 {"dy_mm", {{"type", "number"}}},
                                 {"dz_mm", {{"type", "number"}}},
                                 {"dpitch_deg", {{"type", "number"}}}}}};
const json kArmSchema = {{"type", "object"},
                         {"properties", {{"joints", {{"type", "array"}}}, {"gripper", {{"type", "object"}}}, {"pose", {{"type", "object"}}}}}};

// The step or the target of the body, in the joint's unit: degrees, the gripper's millimetres.
Result<double> jog_target(const json& body, bool gripper, double current) {
    const char* step_field = gripper ? "step_mm" : "step_deg";
    const char* target_field = gripper ? "target_mm" : "target_deg";
    Error error;
    const auto step = optional_number(body, step_field, error);
    const auto target = optional_number(body, target_field, error);
    if (!error.code.empty()) return error;
    if (step.has_value() == target.has_value())
        return field_error(step_field, std::string("give exactly one of ") + step_field + " and " + target_field);
    return step ? current + *step : *target;
}

Status within_limits(const Domain& d, int joint, double target_deg_or_mm) {
    if (joint == kGripper) {
        const auto& cal = d.arm.gripper.calibration;
        const double width = target_deg_or_mm / 1000;
        if (width < cal.closed_width_m - 1e-9 || width > cal.open_width_m + 1e-9) {
            return make_error("width_out_of_range", "gripper opening " + std::to_string(target_deg_or_mm) +
                                                        " mm is outside " + std::to_string(cal.closed_width_m * 1000) +
                                                        ".." + std::to_string(cal.open_width_m * 1000) + " mm");
        }
        return Ok{};
    }
    const auto& j = d.arm.joints[static_cast<std::size_t>(joint)];
    if (!j.limits.contains(target_deg_or_mm * kDeg)) {
        return make_error("joint_limit", j.name + " " + std::to_string(target_deg_or_mm) + " deg is outside " +
                                             std::to_string(j.limits.min_rad / kDeg) + ".." +
                                             std::to_string(j.limits.max_rad / kDeg) + " deg");
    }
    return Ok{};
}

awaitable<api::Response> jog(Domain& d, api::RequestContext& ctx) {
    auto body = body_object(ctx);
    if (!body) co_return domain_error(body.error());
    const auto joint = joint_field(**body);
    if (!joint) co_return bad_request(joint.error());
    auto state = d.motion_exec->current();
    if (!state) co_return domain_error(state.error());
    const bool gripper = *joint == kGripper;
    const double now = gripper ? state->gripper_width_m * 1000 : state->q[*joint] / kDeg;
    const auto target = jog_target(**body, gripper, now);
    if (!target) co_return bad_request(target.error());
    if (auto inside = within_limits(d, *joint, *target); !inside) co_return domain_error(inside.error());
    if (gripper) {
        state->gripper_width_m = *target / 1000;
    } else {
        state->q[*joint] = *target * kDeg;
    }
    if (auto moved = co_await d.motion_exec->move_to(*state); !moved) co_return domain_error(moved.error());
    co_return api::json_response(arm_json(d.arm, d.device->state()));
}

awaitable<api::Response> jog_continuous(Domain& d, api::RequestContext& ctx) {
    const auto received = std::chrono::steady_clock::now();
    auto body = body_object(ctx);
    if (!body) co_return domain_error(body.error());
    const auto joint = joint_field(**body);
    if (!joint) co_return bad_request(joint.error());
    const auto direction = required_number(**body, "direction");
    if (!direction) co_return bad_request(direction.error());
    if (*direction != 1 && *direction != -1) co_return bad_request(field_error("direction", "must be 1 or -1"));
    Error error;
    const double speed = optional_number(**body, "speed_deg_s", error).value_or(20.0);
    if (!error.code.empty()) co_return bad_request(error);
    if (speed <= 0) co_return bad_request(field_error("speed_deg_s", "must be positive"));
    if (auto started = co_await d.motion_exec->start_continuous({*joint, static_cast<int>(*direction), speed}); !started)
        co_return domain_error(started.error());
    // From the parsed request to its move line's write to the port (the latest line written, so
    // never less): the command path the bench holds to its goal.
    const std::chrono::duration<double, std::milli> to_wire = d.device->last_line_written() - received;
    co_return api::json_response(
        {{"active", true}, {"deadman_ms", sorting::MotionExecutor::kDeadman.count()}, {"serial_write_ms", to_wire.count()}});
}

api::Response keepalive(Domain& d) {
    if (!d.motion_exec->keepalive()) return api::error_response(409, "no_jog", "no continuous jog is running");
    return api::json_response({{"active", true}, {"deadman_ms", sorting::MotionExecutor::kDeadman.count()}});
}

awaitable<api::Response> stop(Domain& d) {
    if (auto stopped = co_await d.motion_exec->stop(); !stopped) co_return domain_error(stopped.error());
    co_return api::json_response(arm_json(d.arm, d.device->state()));
}

awaitable<api::Response> jog_cartesian(Domain& d, api::RequestContext& ctx) {
    auto body = body_object(ctx);
    if (!body) co_return domain_error(body.error());
    Error error;
    const double dx = optional_number(**body, "dx_mm", error).value_or(0);
    const double dy = optional_number(**body, "dy_mm", error).value_or(0);
    const double dz = optional_number(**body, "dz_mm", error).value_or(0);
    const double dpitch = optional_number(**body, "dpitch_deg", error).value_or(0);
    if (!error.code.empty()) co_return bad_request(error);
    const auto state = d.motion_exec->current();
    if (!state) co_return domain_error(state.error());
    arm::Pose target = arm::grip_pose(d.arm.geometry, state->q);
    target.position_m += Eigen::Vector3d(dx, dy, dz) * kMm;
    target.pitch_rad += dpitch * kDeg;
    if (auto moved = co_await d.motion_exec->move_straight(target); !moved) co_return domain_error(moved.error());
    co_return api::json_response(arm_json(d.arm, d.device->state()));
}

}  // namespace

void add_jog_routes(api::Server& server, Domain& d) {
    auto& r = server.router();
    r.add("POST", "/api/jog",
          {.summary = "Jog one joint by a step or to a target", .access = api::Access::control,
           .request_schema = kJogSchema, .response_schema = kArmSchema},
          api::Handler([&d](api::RequestContext& ctx) { return jog(d, ctx); }));
    r.add("POST", "/api/jog/continuous",
          {.summary = "Jog one joint until keepalives stop (dead-man ~300 ms)", .access = api::Access::control,
           .request_schema = kContinuousSchema, .response_schema = {{"type", "object"}}},
          api::Handler([&d](api::RequestContext& ctx) { return jog_continuous(d, ctx); }));
    r.add("POST", "/api/jog/keepalive",
          {.summary = "Keep a continuous jog going", .access = api::Access::control,
           .response_schema = {{"type", "object"}}},
          api::SyncHandler([&d](api::RequestContext&) { return keepalive(d); }));
    r.add("POST", "/api/jog/stop",
          {.summary = "Stop any jog or manual move now; the arm holds", .access = api::Access::control,
           .response_schema = kArmSchema},
          api::Handler([&d](api::RequestContext&) { return stop(d); }));
    r.add("POST", "/api/jog/cartesian",
          {.summary = "Move the grip point along a straight line through the IK", .access = api::Access::control,
           .request_schema = kCartesianSchema, .response_schema = kArmSchema},
          api::Handler([&d](api::RequestContext& ctx) { return jog_cartesian(d, ctx); }));
}

}  // namespace armd::routes
