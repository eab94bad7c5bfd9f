// POST /api/move/joints, /api/move/pose and /api/gripper.
#include <cmath>

#include "api/schema.hpp"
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

const api::BodySpec kJoints{{angles_field(), {.name = "gripper_mm", .unit = "mm"}}};
const api::BodySpec kPose{{{.name = "x_mm", .required = true, .unit = "mm"},
                           {.name = "y_mm", .required = true, .unit = "mm"},
                           {.name = "z_mm", .required = true, .unit = "mm"},
                           {.name = "pitch_deg", .required = true, .unit = "deg"},
                           {.name = "roll_deg", .unit = "deg", .description = "0 if absent"}}};
const api::BodySpec kGripper{{{.name = "action", .type = api::FieldType::string, .one_of = {"open", "close"}},
                              {.name = "opening_mm", .unit = "mm"}}};

// Where the arm is, or the taught start pose for what is not known: the IK picks the solution
// nearest to it, and a limp gripper keeps the start pose's opening.
motion::ArmState reference_state(const Domain& d) {
    const auto& start = d.sorting->config().poses.start;
    return d.motion_exec->known_or({start.q, start.gripper_width_m});
}

Result<arm::JointVector> within_limits(const Domain& d, const api::Body& body) {
    const auto q = joint_angles(body);
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& joint = d.arm.joints[static_cast<std::size_t>(i)];
        if (!joint.limits.contains(q[i]))
            return make_field_error("joint_limit", "angles_deg",
                                    joint.name + " " + std::to_string(q[i] / kDeg) + " deg is outside its limits");
    }
    return q;
}

awaitable<api::Response> moved(Domain& d, Status result) {
    if (!result) co_return domain_error(result.error());
    co_return api::json_response(arm_json(d.arm, d.device->state()));
}

awaitable<api::Response> move_joints(Domain& d, api::RequestContext& ctx) {
    const api::Body& body = ctx.body_fields();
    const auto q = within_limits(d, body);
    if (!q) co_return domain_error(q.error());
    const auto gripper_mm = body.optional_number("gripper_mm");
    motion::ArmState target{*q, gripper_mm ? *gripper_mm / 1000 : reference_state(d).gripper_width_m};
    co_return co_await moved(d, co_await d.motion_exec->move_to(target));
}

arm::Pose pose_field(const api::Body& body) {
    arm::Pose pose;
    pose.position_m = Eigen::Vector3d(body.number("x_mm"), body.number("y_mm"), body.number("z_mm")) / 1000;
    pose.pitch_rad = body.number("pitch_deg") * kDeg;
    pose.roll_rad = body.optional_number("roll_deg").value_or(0) * kDeg;
    return pose;
}

awaitable<api::Response> move_pose(Domain& d, api::RequestContext& ctx) {
    const arm::Pose pose = pose_field(ctx.body_fields());
    auto target = reference_state(d);
    const auto q = arm::solve_ik(d.arm, pose, target.q);
    if (!q) co_return domain_error(q.error());
    target.q = *q;
    co_return co_await moved(d, co_await d.motion_exec->move_to(target));
}

Result<double> gripper_width(const Domain& d, const api::Body& body) {
    const auto& cal = d.arm.gripper.calibration;
    const auto action = body.optional_string("action");
    const auto opening = body.optional_number("opening_mm");
    if (action.has_value() == opening.has_value())
        return field_error("action", "give exactly one of action (open, close) and opening_mm");
    if (opening) return *opening / 1000;
    return *action == "open" ? cal.open_width_m : cal.closed_width_m;
}

awaitable<api::Response> gripper(Domain& d, api::RequestContext& ctx) {
    const auto width = gripper_width(d, ctx.body_fields());
    if (!width) co_return bad_request(width.error());
    co_return co_await moved(d, co_await d.motion_exec->move_gripper(*width));
}

}  // namespace

void add_move_routes(api::Server& server, Domain& d) {
    auto& r = server.router();
    const json arm = api::schema::ref("Arm");
    r.add("POST", "/api/move/joints",
          {.summary = "Move to joint angles (power-aware plan)", .access = api::Access::control,
           .body = kJoints, .response_schema = arm, .errors = motion_errors()},
          api::Handler([&d](api::RequestContext& ctx) { return move_joints(d, ctx); }));
    r.add("POST", "/api/move/pose",
          {.summary = "Move the grip point to a pose through the IK; 422 out_of_reach, below_table, joint_limit",
           .access = api::Access::control, .body = kPose, .response_schema = arm, .errors = motion_errors()},
          api::Handler([&d](api::RequestContext& ctx) { return move_pose(d, ctx); }));
    r.add("POST", "/api/gripper",
          {.summary = "Open or close the gripper, or set its opening", .access = api::Access::control,
           .body = kGripper, .response_schema = arm, .errors = motion_errors()},
          api::Handler([&d](api::RequestContext& ctx) { return gripper(d, ctx); }));
}

}  // namespace armd::routes
