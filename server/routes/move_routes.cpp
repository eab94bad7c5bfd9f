// POST /api/move/joints, /api/move/pose and /api/gripper.
#include <cmath>

#include "arm/inverse_kinematics.hpp"
#include "common/units.hpp"
#include "routes/body.hpp"
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

const json kArmSchema = {{"type", "object"},
                         {"properties", {{"joints", {{"type", "array"}}}, {"gripper", {{"type", "object"}}}, {"pose", {{"type", "object"}}}}}};
const json kJointsSchema = {
    {"type", "object"},
    {"required", {"angles_deg"}},
    {"properties",
     {{"angles_deg", {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", 5}, {"maxItems", 5}}},
      {"gripper_mm", {{"type", "number"}}}}}};
const json kPoseSchema = {{"type", "object"},
                          {"required", {"x_mm", "y_mm", "z_mm", "pitch_deg"}},
                          {"properties",
                           {{"x_mm", {{"type", "number"}}},
                            {"y_mm", {{"type", "number"}}},
                            {"z_mm", {{"type", "number"}}},
                            {"pitch_deg", {{"type", "number"}}},
                            {"roll_deg", {{"type", "number"}}}}}};
const json kGripperSchema = {{"type", "object"},
                             {"properties",
                              {{"action", {{"type", "string"}, {"enum", {"open", "close"}}}},
                               {"opening_mm", {{"type", "number"}}}}}};

// Where the arm is, or the taught start pose for what is not known: the IK picks the solution
// nearest to it, and a limp gripper keeps the start pose's opening.
motion::ArmState reference_state(const Domain& d) {
    const auto& start = d.sorting->config().poses.start;
    return d.motion_exec->known_or({start.q, start.gripper_width_m});
}

Result<arm::JointVector> angles_field(const Domain& d, const json& body) {
    auto q = joint_angles(body);
    if (!q) return q;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& joint = d.arm.joints[static_cast<std::size_t>(i)];
        if (!joint.limits.contains((*q)[i]))
            return make_error("joint_limit", joint.name + " " + std::to_string((*q)[i] / kDeg) +
                                                 " deg is outside its limits");
    }
    return q;
}

api::Response refused(const Error& error) {
    return error.code == "invalid_request" ? bad_request(error) : domain_error(error);
}

awaitable<api::Response> moved(Domain& d, Status result) {
    if (!result) co_return domain_error(result.error());
    co_return api::json_response(arm_json(d.arm, d.device->state()));
}

awaitable<api::Response> move_joints(Domain& d, api::RequestContext& ctx) {
    auto body = body_object(ctx);
    if (!body) co_return domain_error(body.error());
    const auto q = angles_field(d, **body);
    if (!q) co_return refused(q.error());
    Error error;
    const auto gripper_mm = optional_number(**body, "gripper_mm", error);
    if (!error.code.empty()) co_return bad_request(error);
    motion::ArmState target{*q, gripper_mm ? *gripper_mm / 1000 : reference_state(d).gripper_width_m};
    co_return co_await moved(d, co_await d.motion_exec->move_to(target));
}

Result<arm::Pose> pose_field(const json& body) {
    arm::Pose pose;
    for (int axis = 0; axis < 3; ++axis) {
        static constexpr const char* kAxes[] = {"x_mm", "y_mm", "z_mm"};
        const auto value = required_number(body, kAxes[axis]);
        if (!value) return value.error();
        pose.position_m[axis] = *value / 1000;
    }
    const auto pitch = required_number(body, "pitch_deg");
    if (!pitch) return pitch.error();
    pose.pitch_rad = *pitch * kDeg;
    Error error;
    pose.roll_rad = optional_number(body, "roll_deg", error).value_or(0) * kDeg;
    if (!error.code.empty()) return error;
    return pose;
}

awaitable<api::Response> move_pose(Domain& d, api::RequestContext& ctx) {
    auto body = body_object(ctx);
    if (!body) co_return domain_error(body.error());
    const auto pose = pose_field(**body);
    if (!pose) co_return bad_request(pose.error());
    auto target = reference_state(d);
    const auto q = arm::solve_ik(d.arm, *pose, target.q);
    if (!q) co_return domain_error(q.error());
    target.q = *q;
    co_return co_await moved(d, co_await d.motion_exec->move_to(target));
}

Result<double> gripper_width(const Domain& d, const json& body) {
    const auto& cal = d.arm.gripper.calibration;
    const auto action = body.find("action");
    Error error;
    const auto opening = optional_number(body, "opening_mm", error);
    if (!error.code.empty()) return error;
    if ((action != body.end()) == opening.has_value())
        return field_error("action", "give exactly one of action (open, close) and opening_mm");
    if (opening) return *opening / 1000;
    if (*action == "open") return cal.open_width_m;
    if (*action == "close") return cal.closed_width_m;
    return field_error("action", "must be open or close");
}

awaitable<api::Response> gripper(Domain& d, api::RequestContext& ctx) {
    auto body = body_object(ctx);
    if (!body) co_return domain_error(body.error());
    const auto width = gripper_width(d, **body);
    if (!width) co_return bad_request(width.error());
    co_return co_await moved(d, co_await d.motion_exec->move_gripper(*width));
}

}  // namespace

void add_move_routes(api::Server& server, Domain& d) {
    auto& r = server.router();
    r.add("POST", "/api/move/joints",
          {.summary = "Move to joint angles (power-aware plan)", .access = api::Access::control,
           .request_schema = kJointsSchema, .response_schema = kArmSchema},
          api::Handler([&d](api::RequestContext& ctx) { return move_joints(d, ctx); }));
    r.add("POST", "/api/move/pose",
          {.summary = "Move the grip point to a pose through the IK; 422 out_of_reach, below_table, joint_limit",
           .access = api::Access::control, .request_schema = kPoseSchema, .response_schema = kArmSchema},
          api::Handler([&d](api::RequestContext& ctx) { return move_pose(d, ctx); }));
    r.add("POST", "/api/gripper",
          {.summary = "Open or close the gripper, or set its opening", .access = api::Access::control,
           .request_schema = kGripperSchema, .response_schema = kArmSchema},
          api::Handler([&d](api::RequestContext& ctx) { return gripper(d, ctx); }));
}

}  // namespace armd::routes
