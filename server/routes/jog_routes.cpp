// POST /api/jog, /api/jog/continuous, /api/jog/keepalive, /api/jog/stop, /api/jog/cartesian.
#include <chrono>
#include <cmath>

#include "arm/kinematics.hpp"
#include "api/schema.hpp"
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

const api::BodySpec kJog{{joint_field(),
                         {.name = "step_deg", .unit = "deg"},
                         {.name = "target_deg", .unit = "deg"},
                         {.name = "step_mm", .unit = "mm", .description = "gripper only"},
                         {.name = "target_mm", .unit = "mm", .description = "gripper only"}}};
const api::BodySpec kContinuous{{joint_field(),
                                {.name = "direction", .type = api::FieldType::integer, .required = true, .one_of = {1, -1}},
                                {.name = "speed_deg_s", .minimum = 0, .exclusive_minimum = true, .unit = "deg/s",
                                 .description = "20 if absent"}}};
const api::BodySpec kCartesian{{{.name = "dx_mm", .unit = "mm"},
                                {.name = "dy_mm", .unit = "mm"},
                                {.name = "dz_mm", .unit = "mm"},
                                {.name = "dpitch_deg", .unit = "deg"}}};

// The step or the target of the body, in the joint's unit: degrees, the gripper's millimetres.
Result<double> jog_target(const api::Body& body, bool gripper, double current) {
    const char* step_field = gripper ? "step_mm" : "step_deg";
    const char* target_field = gripper ? "target_mm" : "target_deg";
    const char* other_step = gripper ? "step_deg" : "step_mm";
    const char* other_target = gripper ? "target_deg" : "target_mm";
    for (const char* other : {other_step, other_target}) {
        if (body.has(other)) return field_error(other, std::string("is for the ") + (gripper ? "joints" : "gripper"));
    }
    const auto step = body.optional_number(step_field);
    const auto target = body.optional_number(target_field);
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
    const api::Body& body = ctx.body_fields();
    const int joint = joint_index(body.string("joint"));
    auto state = d.motion_exec->current();
    if (!state) co_return domain_error(state.error());
    const bool gripper = joint == kGripper;
    const double now = gripper ? state->gripper_width_m * 1000 : state->q[joint] / kDeg;
    const auto target = jog_target(body, gripper, now);
    if (!target) co_return bad_request(target.error());
    if (auto inside = within_limits(d, joint, *target); !inside) co_return domain_error(inside.error());
    if (gripper) {
        state->gripper_width_m = *target / 1000;
    } else {
        state->q[joint] = *target * kDeg;
    }
    if (auto moved = co_await d.motion_exec->move_to(*state); !moved) co_return domain_error(moved.error());
    co_return api::json_response(arm_json(d.arm, d.device->state()));
}

awaitable<api::Response> jog_continuous(Domain& d, api::RequestContext& ctx) {
    const auto received = std::chrono::steady_clock::now();
    const api::Body& body = ctx.body_fields();
    const int joint = joint_index(body.string("joint"));
    const auto direction = static_cast<int>(body.number("direction"));
    const double speed = body.optional_number("speed_deg_s").value_or(20.0);
    if (auto started = co_await d.motion_exec->start_continuous({joint, direction, speed}); !started)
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
    const api::Body& body = ctx.body_fields();
    const double dx = body.optional_number("dx_mm").value_or(0);
    const double dy = body.optional_number("dy_mm").value_or(0);
    const double dz = body.optional_number("dz_mm").value_or(0);
    const double dpitch = body.optional_number("dpitch_deg").value_or(0);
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
    using namespace api::schema;
    auto& r = server.router();
    const json active = object({{"active", boolean()}, {"deadman_ms", integer("ms")}});
    json started = active;
    started["properties"]["serial_write_ms"] = with_description(number("ms"), "from the parsed request to its line on the port");
    started["required"].push_back("serial_write_ms");
    const auto no_jog = api::ErrorSpec{409, {"no_jog"}};
    r.add("POST", "/api/jog",
          {.summary = "Jog one joint by a step or to a target", .access = api::Access::control,
           .body = kJog, .response_schema = ref("Arm"), .errors = motion_errors()},
          api::Handler([&d](api::RequestContext& ctx) { return jog(d, ctx); }));
    r.add("POST", "/api/jog/continuous",
          {.summary = "Jog one joint until keepalives stop (dead-man ~300 ms)", .access = api::Access::control,
           .body = kContinuous, .response_schema = started, .errors = motion_errors()},
          api::Handler([&d](api::RequestContext& ctx) { return jog_continuous(d, ctx); }));
    r.add("POST", "/api/jog/keepalive",
          {.summary = "Keep a continuous jog going", .access = api::Access::control,
           .response_schema = active, .errors = {no_jog}},
          api::SyncHandler([&d](api::RequestContext&) { return keepalive(d); }));
    r.add("POST", "/api/jog/stop",
          {.summary = "Stop any jog or manual move now; the arm holds", .access = api::Access::control,
           .response_schema = ref("Arm"), .errors = motion_errors()},
          api::Handler([&d](api::RequestContext&) { return stop(d); }));
    r.add("POST", "/api/jog/cartesian",
          {.summary = "Move the grip point along a straight line through the IK", .access = api::Access::control,
           .body = kCartesian, .response_schema = ref("Arm"), .errors = motion_errors()},
          api::Handler([&d](api::RequestContext& ctx) { return jog_cartesian(d, ctx); }));
}

}  // namespace armd::routes
