// The servos' guided calibration: GET /api/calibration/servos (the reference poses, what is
// recorded, the calibration in effect and its history); POST .../{joint}/references/{n} records
// the pulse the board holds as reference n; DELETE .../{joint}/references forgets them;
// POST .../{joint} fits, applies and saves; POST .../{joint}/ends marks the end stop the joint
// stands on, backs it off and saves the range into the config and the board's EEPROM.
#include <cmath>

#include "api/schema.hpp"
#include "calibration/reference_poses.hpp"
#include "common/log.hpp"
#include "common/units.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using nlohmann::json;

namespace {

Result<int> joint_param(api::RequestContext& ctx) {
    const std::string name(ctx.param("joint"));
    for (int i = 0; i < arm::kJointCount; ++i) {
        if (arm::kJointNames[static_cast<std::size_t>(i)] == name) return i;
    }
    return make_error("unknown_joint", "'" + name + "' is not a joint (base, shoulder, elbow, wrist, wrist_rotate)");
}

Result<int> reference_param(api::RequestContext& ctx) {
    const std::string n(ctx.param("reference"));
    if (n == "1" || n == "2") return n == "1" ? 0 : 1;
    return make_error("unknown_reference", "each joint has references 1 and 2, not '" + n + "'");
}

json degrees(const arm::JointVector& q) {
    json out = json::array();
    for (int i = 0; i < arm::kJointCount; ++i) out.push_back(q[i] / kDeg);
    return out;
}

// The angles the joint can be driven to: its limits, and what its pulse range reaches.
json reach_deg(const arm::JointConfig& joint) {
    const auto& c = joint.calibration;
    const double a = c.neutral_rad + (c.min_us - c.neutral_us) / (c.direction * c.us_per_rad);
    const double b = c.neutral_rad + (c.max_us - c.neutral_us) / (c.direction * c.us_per_rad);
    return {std::max(joint.limits.min_rad, std::min(a, b)) / kDeg, std::min(joint.limits.max_rad, std::max(a, b)) / kDeg};
}

json joint_json(const Domain& d, int joint) {
    const auto& config = d.arm.joints[static_cast<std::size_t>(joint)];
    const auto& recorded = d.calibrator->recorded(joint);
    json references = json::array();
    for (std::size_t i = 0; i < 2; ++i) {
        const auto& ref = calibration::reference_poses(joint)[i];
        references.push_back({{"angle_deg", ref.angle_rad / kDeg},
                              {"looks_like", ref.looks_like},
                              {"pose_deg", degrees(ref.pose)},
                              {"recorded_us", recorded[i] ? json(*recorded[i]) : json(nullptr)}});
    }
    const auto& c = config.calibration;
    const auto& ranges = d.calibrator->section().ranges;
    const auto range = ranges.find(config.name);
    return {{"name", config.name},
            {"channel", config.channel},
            {"references", references},
            {"calibration", {{"neutral_us", c.neutral_us}, {"neutral_deg", c.neutral_rad / kDeg},
                             {"us_per_deg", c.us_per_rad * kDeg}, {"direction", c.direction},
                             {"min_us", c.min_us}, {"max_us", c.max_us}}},
            {"measured", d.calibrator->section().servos.contains(config.name)},
            {"range", range == ranges.end() ? json(nullptr) : json(calibration::range_json(range->second))},
            {"reach_deg", reach_deg(config)}};
}

json calibration_json(const Domain& d) {
    json joints = json::array();
    for (int i = 0; i < arm::kJointCount; ++i) joints.push_back(joint_json(d, i));
    json history = json::array();
    for (const auto& record : d.calibrator->section().history) history.push_back(json(calibration::record_json(record)));
    json ends = json::array();
    for (const auto& record : d.calibrator->section().end_history) ends.push_back(json(calibration::end_record_json(record)));
    return {{"version", d.calibrator->section().latest_version()}, {"joints", joints}, {"history", history},
            {"end_history", ends}};
}

api::Response record(Domain& d, api::RequestContext& ctx) {
    const auto joint = joint_param(ctx);
    if (!joint) return domain_error(joint.error());
    const auto reference = reference_param(ctx);
    if (!reference) return domain_error(reference.error());
    if (auto recorded = d.calibrator->record(*joint, *reference); !recorded) return domain_error(recorded.error());
    return api::json_response(joint_json(d, *joint));
}

api::Response discard(Domain& d, api::RequestContext& ctx) {
    const auto joint = joint_param(ctx);
    if (!joint) return domain_error(joint.error());
    d.calibrator->discard(*joint);
    return api::json_response(joint_json(d, *joint));
}

api::Response save(Domain& d, api::RequestContext& ctx) {
    const auto joint = joint_param(ctx);
    if (!joint) return domain_error(joint.error());
    auto saved = d.calibrator->save(*joint);
    if (!saved) return domain_error(saved.error());
    log::info("calibration.saved", {{"joint", saved->joint}, {"version", static_cast<long long>(saved->version)}});
    return api::json_response({{"record", json(calibration::record_json(*saved))}, {"joint", joint_json(d, *joint)}});
}

// The joint backed off its stop before the new range is in effect: the pulse it holds at the stop
// lies outside that range, where its angle could not be read.
boost::asio::awaitable<api::Response> mark_end(Domain& d, api::RequestContext& ctx) {
    const auto joint = joint_param(ctx);
    if (!joint) co_return domain_error(joint.error());
    if (d.firmware->busy()) co_return domain_error(make_error("flash_running", "the board is being flashed"));
    const auto mark = d.calibrator->find_end(*joint);
    if (!mark) co_return domain_error(mark.error());
    auto target = d.motion_exec->current();
    if (!target) co_return domain_error(target.error());
    target->q[*joint] = mark->back_off_rad;
    if (auto backed_off = co_await d.motion_exec->move_to(*target); !backed_off) co_return domain_error(backed_off.error());
    const auto saved = d.calibrator->save_end(*joint, *mark);
    if (!saved) co_return domain_error(saved.error());
    log::info("calibration.end_saved", {{"joint", saved->joint}, {"end", calibration::end_name(saved->end)},
                                        {"limit_us", mark->limit_us}, {"version", static_cast<long long>(saved->version)}});
    // Saved in the config, the range reaches the board at its next handshake if not now.
    const auto written = co_await d.device->save_settings();
    if (!written) log::warn("calibration.eeprom_unwritten", {{"error", written.error().message}});
    co_return api::json_response({{"record", json(calibration::end_record_json(*saved))},
                                  {"joint", joint_json(d, *joint)},
                                  {"eeprom", written ? json("written") : json(written.error().message)}});
}

json range_schema() {
    using namespace api::schema;
    return object({{"min_us", number("us")}, {"max_us", number("us")}});
}

json end_record_schema() {
    using namespace api::schema;
    return object({{"version", integer()},
                   {"at", string()},
                   {"joint", string()},
                   {"end", text({"min", "max"})},
                   {"stop_us", with_description(number("us"), "the pulse the board held at the stop")},
                   {"before", range_schema()},
                   {"after", range_schema()}});
}

json mapping_schema() {
    using namespace api::schema;
    return object({{"neutral_us", number("us")}, {"us_per_deg", number("us/deg")}, {"direction", integer()}});
}

json record_schema() {
    using namespace api::schema;
    return object({{"version", integer()},
                   {"at", string()},
                   {"joint", string()},
                   {"references", array(object({{"angle_deg", number("deg")}, {"pulse_us", number("us")}}), 2)},
                   {"before", mapping_schema()},
                   {"after", mapping_schema()}});
}

json joint_schema() {
    using namespace api::schema;
    const json reference = object({{"angle_deg", number("deg")},
                                   {"looks_like", string()},
                                   {"pose_deg", array(number("deg"), arm::kJointCount)},
                                   {"recorded_us", with_description(nullable(number("us")), "the pulse recorded")}});
    return object({{"name", string()},
                   {"channel", integer()},
                   {"references", array(reference, 2)},
                   {"calibration", object({{"neutral_us", number("us")}, {"neutral_deg", number("deg")},
                                           {"us_per_deg", number("us/deg")}, {"direction", integer()},
                                           {"min_us", number("us")}, {"max_us", number("us")}})},
                   {"measured", with_description(boolean(), "calibrated on this arm, not the config's nominal")},
                   {"range", with_description(nullable(range_schema()), "the pulse range its end stops leave; null: the config's")},
                   {"reach_deg", with_description(array(number("deg"), 2), "the limits the servo's pulse range can drive")}});
}

}  // namespace

void add_calibration_routes(api::Server& server, Domain& d) {
    using namespace api::schema;
    auto& r = server.router();
    const api::ErrorSpec unknown_joint{404, {"unknown_joint"}};
    r.add("GET", "/api/calibration/servos",
          {.summary = "The servos' reference poses, what is recorded, the calibration in effect and its history",
           .access = api::Access::public_read,
           .response_schema = object({{"version", integer()},
                                      {"joints", array(joint_schema())},
                                      {"history", array(record_schema())},
                                      {"end_history", array(end_record_schema())}})},
          api::SyncHandler([&d](api::RequestContext&) { return api::json_response(calibration_json(d)); }));
    r.add("POST", "/api/calibration/servos/{joint}/references/{reference}",
          {.summary = "Record the pulse the joint holds as reference 1 or 2: the real arm matches that reference pose",
           .access = api::Access::control, .response_schema = joint_schema(),
           .errors = {{404, {"unknown_joint", "unknown_reference"}}, {409, {"motion_running"}}, {422, {"link_down", "servo_limp"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return record(d, ctx); }));
    r.add("DELETE", "/api/calibration/servos/{joint}/references",
          {.summary = "Forget the joint's recorded references", .access = api::Access::control,
           .response_schema = joint_schema(), .errors = {unknown_joint}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return discard(d, ctx); }));
    r.add("POST", "/api/calibration/servos/{joint}",
          {.summary = "Fit the joint's servo to its two references, put it in effect and save it into the config",
           .access = api::Access::control,
           .response_schema = object({{"record", record_schema()}, {"joint", joint_schema()}}),
           .errors = {unknown_joint,
                      {409, {"job_running", "motion_running", "flash_running"}},
                      {422, {"references_missing", "references_too_close", "implausible_fit", "invalid_settings"}},
                      {500, {"config_unwritable", "config_unreadable", "config_syntax"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return save(d, ctx); }));
    r.add("POST", "/api/calibration/servos/{joint}/ends",
          {.summary = "Mark the end stop the joint stands on: back it off a margin, put the range in effect, save it "
                      "into the config and the board's EEPROM limits",
           .access = api::Access::control,
           .response_schema = object({{"record", end_record_schema()},
                                      {"joint", joint_schema()},
                                      {"eeprom", with_description(string(), "\"written\", or why not (then at the next connect)")}}),
           .errors = with(motion_errors(), {unknown_joint,
                                            {409, {"flash_running"}},
                                            {422, {"servo_limp", "range_too_narrow"}},
                                            {500, {"config_unwritable", "config_unreadable", "config_syntax"}}})},
          api::Handler([&d](api::RequestContext& ctx) { return mark_end(d, ctx); }));
}

}  // namespace armd::routes
