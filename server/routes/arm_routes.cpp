// GET /api/arm/model, POST /api/arm/statics, GET /api/arm/workspace.
#include <memory>

#include "api/schema.hpp"
#include "arm/dh_chain.hpp"
#include "arm/statics.hpp"
#include "arm/workspace.hpp"
#include "common/units.hpp"
#include "routes/body.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using nlohmann::json;

namespace {

constexpr int kWorkspaceSamples = 20000;

const api::BodySpec kStatics{{angles_field(), {.name = "payload_g", .minimum = 0, .unit = "g", .description = "0 if absent"}}};

json geometry_json(const arm::Geometry& g) {
    return {{"base_height_mm", g.base_height_m * 1000}, {"upper_arm_mm", g.upper_arm_m * 1000},
            {"forearm_mm", g.forearm_m * 1000},         {"grip_mm", g.tool_m * 1000},
            {"tool_mm", g.tool_m * 1000},               {"table_z_mm", g.table_z_m * 1000}};
}

json dh_json(const arm::Geometry& g) {
    json rows = json::array();
    const auto table = arm::dh_table(g);
    for (std::size_t i = 0; i < table.size(); ++i) {
        rows.push_back({{"joint", arm::kJointNames[i]},
                        {"a_mm", table[i].a_m * 1000},
                        {"alpha_deg", table[i].alpha_rad / kDeg},
                        {"d_mm", table[i].d_m * 1000},
                        {"theta_offset_deg", table[i].theta_offset_rad / kDeg}});
    }
    return rows;
}

json joints_json(const arm::ArmConfig& arm) {
    json joints = json::array();
    for (const auto& j : arm.joints) {
        joints.push_back({{"name", j.name},
                          {"channel", j.channel},
                          {"min_deg", j.limits.min_rad / kDeg},
                          {"max_deg", j.limits.max_rad / kDeg},
                          {"servo", j.servo.model},
                          {"rated_torque_nm", j.servo.rated_torque_nm}});
    }
    return joints;
}

json model_json(const Domain& d) {
    const auto& a = d.arm;
    const auto& cal = a.gripper.calibration;
    const auto& mount = a.sensor_mount;
    return {{"name", a.name},
            {"geometry", geometry_json(a.geometry)},
            {"tool_mm", a.geometry.tool_m * 1000},
            {"dh", dh_json(a.geometry)},
            {"joints", joints_json(a)},
            {"gripper", {{"channel", a.gripper.channel}, {"min_mm", cal.closed_width_m * 1000}, {"max_mm", cal.open_width_m * 1000}}},
            {"sensor_mount",
             {{"origin_mm", {mount.origin_m.x() * 1000, mount.origin_m.y() * 1000, mount.origin_m.z() * 1000}},
              {"direction", {mount.direction.x(), mount.direction.y(), mount.direction.z()}}}},
            {"layout", d.layout}};
}

api::Response statics(const Domain& d, api::RequestContext& ctx) {
    const api::Body& body = ctx.body_fields();
    const auto q = joint_angles(body);
    const double payload_g = body.optional_number("payload_g").value_or(0);
    json joints = json::array();
    const auto loads = arm::torque_loads(d.arm, q, payload_g / 1000);
    for (std::size_t i = 0; i < loads.size(); ++i) {
        joints.push_back({{"name", arm::kJointNames[i]},
                          {"torque_nm", loads[i].torque_nm},
                          {"rated_nm", loads[i].rated_nm},
                          {"torque_kgcm", loads[i].torque_nm * arm::kKgCmPerNm},
                          {"rated_kgcm", loads[i].rated_nm * arm::kKgCmPerNm},
                          {"ratio", loads[i].ratio()},
                          {"within_rating", loads[i].within_rating()}});
    }
    json out = {{"payload_g", payload_g}, {"joints", joints}, {"max_payload_g", nullptr}, {"limiting_joint", nullptr}};
    if (const auto limit = arm::max_payload(d.arm, q)) {
        out["max_payload_g"] = limit->max_payload_kg * 1000;
        if (limit->limiting_joint >= 0) out["limiting_joint"] = arm::kJointNames[static_cast<std::size_t>(limit->limiting_joint)];
    } else {
        out["overloaded"] = limit.error().message;
    }
    return api::json_response(out);
}

json workspace_json(const arm::ArmConfig& arm) {
    const auto report = arm::sample_workspace(arm, kWorkspaceSamples, 1);
    json bands = json::array();
    for (const auto& b : report.envelope) {
        bands.push_back({{"z_min_mm", b.z_min_m * 1000}, {"z_max_mm", b.z_max_m * 1000},
                         {"radius_min_mm", b.radius_min_m * 1000}, {"radius_max_mm", b.radius_max_m * 1000},
                         {"points", b.points}});
    }
    return {{"samples", report.samples},         {"kept", report.kept},
            {"max_radius_mm", report.max_radius_m * 1000}, {"max_reach_mm", report.max_reach_m * 1000},
            {"z_min_mm", report.z_min_m * 1000}, {"z_max_mm", report.z_max_m * 1000},
            {"envelope", bands}};
}

}  // namespace

void add_arm_routes(api::Server& server, Domain& d) {
    auto& r = server.router();
    r.add("GET", "/api/arm/model",
          {.summary = "Geometry, D-H table, joint limits, gripper, sensor mount, table layout",
           .access = api::Access::public_read, .response_schema = api::schema::ref("ArmModel")},
          api::SyncHandler([&d](api::RequestContext&) { return api::json_response(model_json(d)); }));
    r.add("POST", "/api/arm/statics",
          {.summary = "Holding torque per joint against its rating for a pose and payload; maximum payload",
           .access = api::Access::public_read, .body = kStatics, .response_schema = api::schema::ref("Statics")},
          api::SyncHandler([&d](api::RequestContext& ctx) { return statics(d, ctx); }));
    // Sampling takes a noticeable moment and the arm does not change while the server runs.
    auto cache = std::make_shared<std::optional<json>>();
    r.add("GET", "/api/arm/workspace",
          {.summary = "Reach and envelope of the workspace (sampled once)", .access = api::Access::public_read,
           .response_schema = api::schema::ref("Workspace")},
          api::SyncHandler([&d, cache](api::RequestContext&) {
              if (!*cache) *cache = workspace_json(d.arm);
              return api::json_response(**cache);
          }));
}

}  // namespace armd::routes
