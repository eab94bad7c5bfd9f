#include "routes/domain_schemas.hpp"

#include "api/schema.hpp"
#include "sorting/taught_poses.hpp"
#include "store/sort_modes.hpp"

namespace armd::routes {

using nlohmann::json;
using namespace api::schema;

namespace {

json mode_number() {
    json numbers = json::array();
    for (const auto& mode : store::kSortModes) numbers.push_back(mode.number);
    return {{"type", "integer"}, {"enum", numbers}};
}

json counters() {
    std::vector<Property> counts;
    for (const char* name : {"bad_crc", "timeouts", "firmware_errors", "resends", "resets", "disconnects", "ir_samples"})
        counts.push_back({name, integer()});
    return object(std::move(counts));
}

void add_device(api::Router& r) {
    r.add_schema("Link", object({{"state", text({"disconnected", "connecting", "ready", "fault"})},
                                 {"url", string()},
                                 {"message", string()},
                                 {"board", with_description(text({"botboarduino", "ssc32u"}),
                                                            "the kind the URL names: armd's firmware, or an SSC-32U")},
                                 {"baud", with_description(nullable(integer("baud")),
                                                           "the rate the board answered at; null before it has")},
                                 optional("firmware", object({{"version", string()},
                                                              {"protocol", integer()},
                                                              {"reset_cause", string()}}))}));
    r.add_schema("Device", object({{"state", string()},
                                   {"estop", boolean()},
                                   {"alarm", boolean()},
                                   {"moving", boolean()},
                                   {"board_time_ms", integer("ms")},
                                   {"counters", counters()},
                                   optional("last_alarm", object({{"code", integer()}, {"text", string()}}))}));
    r.add_schema("Joint", object({{"name", text({"base", "shoulder", "elbow", "wrist", "wrist_rotate"})},
                                  {"angle_deg", with_description(nullable(number("deg")), "null while the servo is limp")},
                                  {"pulse_us", integer("us")},
                                  {"min_deg", number("deg")},
                                  {"max_deg", number("deg")},
                                  {"moving", boolean()}}));
    r.add_schema("Gripper", object({{"opening_mm", nullable(number("mm"))},
                                    {"pulse_us", integer("us")},
                                    {"min_mm", number("mm")},
                                    {"max_mm", number("mm")},
                                    {"moving", boolean()}}));
    r.add_schema("Pose", object({{"x_mm", number("mm")},
                                 {"y_mm", number("mm")},
                                 {"z_mm", number("mm")},
                                 {"pitch_deg", number("deg")},
                                 {"roll_deg", number("deg")}}));
    r.add_schema("Arm", object({{"joints", array(ref("Joint"), 5)},
                                {"gripper", ref("Gripper")},
                                {"pose", with_description(nullable(ref("Pose")), "null unless every joint is known")}}));
    r.add_schema("IrSample", object({{"raw", integer()},
                                     {"volts", number("V")},
                                     {"distance_mm", number("mm")},
                                     {"t_ms", integer("ms")},
                                     {"ambiguous", with_description(boolean(), "range is not in_range: distance_mm is not a measurement")},
                                     {"range", with_description(text({"in_range", "near_ambiguous", "beyond_far", "above_peak"}),
                                                                "near_ambiguous: closer than ~10 cm, where two distances give this "
                                                                "voltage; beyond_far: nothing within the curve's far end; "
                                                                "above_peak: stronger than the curve's peak (~6 cm)")}}));
}

void add_jobs(api::Router& r) {
    r.add_schema("Counts", object({{"short", integer()}, {"tall", integer()}, {"flagged", integer()},
                                   {"dropped", integer()}, {"sorted", integer()}}));
    r.add_schema("Job", object({{"id", integer()},
                                {"mode", mode_number()},
                                {"status", text({"running", "pausing", "paused", "stopping", "completed", "stopped",
                                                 "aborted", "error", "interrupted"})},
                                optional("step", with_description(text({"starting", "measuring", "picking", "verifying",
                                                                        "placing", "returning", "idle"}),
                                                                  "live jobs only")),
                                {"message", string()},
                                {"count", nullable(integer())},
                                {"until_empty_s", nullable(number("s"))},
                                optional("parameters", with_description(object({{"mode", mode_number()},
                                                                                 optional("count", integer()),
                                                                                 optional("until_empty_s", number("s"))}),
                                                                         "stored jobs only: as started")),
                                {"counts", ref("Counts")},
                                {"started_at", with_description(string(), "ISO 8601 UTC")},
                                {"ended_at", nullable(string())}}));
    r.add_schema("JobPage", object({{"total", integer()}, {"rows", array(ref("Job"))}}));
    r.add_schema("SortedObject", object({{"id", integer()},
                                         {"job_id", integer()},
                                         {"time", with_description(string(), "ISO 8601 UTC")},
                                         {"mode", mode_number()},
                                         {"class", text({"short", "tall", "unknown"})},
                                         {"height_mm", number("mm")},
                                         {"distance_mm", number("mm")},
                                         {"confidence", number()},
                                         {"destination", string()},
                                         {"cycle_ms", number("ms")},
                                         {"outcome", text({"placed", "dropped", "flagged"})},
                                         {"raw_samples", array(integer())}}));
    r.add_schema("ObjectPage", object({{"total", integer()}, {"rows", array(ref("SortedObject"))}}));
    r.add_schema("ObjectStats",
                 object({{"counts", with_description(map_of(integer()), "total, and per class and per outcome")},
                         {"classes", array(object({{"class", text({"short", "tall", "unknown"})},
                                                   {"count", integer()},
                                                   {"mean_mm", number("mm")},
                                                   {"stddev_mm", number("mm")}}))},
                         {"histogram", array(object({{"from_mm", number("mm")}, {"to_mm", number("mm")}, {"count", integer()}}))},
                         {"bin_mm", number("mm")},
                         {"mean_mm", nullable(number("mm"))},
                         {"stddev_mm", nullable(number("mm"))},
                         {"throughput_per_min", nullable(number())}}));
    r.add_schema("CarriedObject",
                 object({{"job_id", integer()},
                         {"from_job_id", integer()},
                         {"phase", text({"picked", "carrying", "releasing"})},
                         {"fate", text({"forget", "lost", "put_back", "place", "release_here", "moved"})},
                         optional("object_id", integer()),
                         optional("height_mm", number("mm"))}));
}

json placed_area() {
    return object({{"name", string()}, {"x_mm", number("mm")}, {"y_mm", number("mm")},
                   optional("width_mm", number("mm")), optional("depth_mm", number("mm")),
                   optional("radius_mm", number("mm")), optional("rows", integer()), optional("cols", integer())});
}

void add_arm(api::Router& r) {
    std::vector<Property> geometry;
    for (const char* name : {"base_height_mm", "upper_arm_mm", "forearm_mm", "grip_mm", "tool_mm", "table_z_mm"})
        geometry.push_back({name, number("mm")});
    r.add_schema("ArmModel",
                 object({{"name", string()},
                         {"geometry", object(std::move(geometry))},
                         {"tool_mm", number("mm")},
                         {"dh", array(object({{"joint", string()}, {"a_mm", number("mm")}, {"alpha_deg", number("deg")},
                                              {"d_mm", number("mm")}, {"theta_offset_deg", number("deg")}}), 5)},
                         {"joints", array(object({{"name", string()}, {"channel", integer()}, {"min_deg", number("deg")},
                                                  {"max_deg", number("deg")}, {"servo", string()},
                                                  {"rated_torque_nm", number("N m")}}), 5)},
                         {"gripper", object({{"channel", integer()}, {"min_mm", number("mm")}, {"max_mm", number("mm")}})},
                         {"sensor_mount", object({{"origin_mm", array(number("mm"), 3)}, {"direction", array(number(), 3)}})},
                         {"layout", object({{"sorting_area", placed_area()},
                                            {"bins", array(placed_area())},
                                            {"areas", array(placed_area())}})}}));
    r.add_schema("Statics",
                 object({{"payload_g", number("g")},
                         {"joints", array(object({{"name", string()}, {"torque_nm", number("N m")}, {"rated_nm", number("N m")},
                                                  {"torque_kgcm", number("kg cm")}, {"rated_kgcm", number("kg cm")},
                                                  {"ratio", number()}, {"within_rating", boolean()}}), 5)},
                         {"max_payload_g", nullable(number("g"))},
                         {"limiting_joint", nullable(string())},
                         optional("overloaded", with_description(string(), "why no payload can be held"))}));
    r.add_schema("Workspace",
                 object({{"samples", integer()}, {"kept", integer()}, {"max_radius_mm", number("mm")},
                         {"max_reach_mm", number("mm")}, {"z_min_mm", number("mm")}, {"z_max_mm", number("mm")},
                         {"envelope", array(object({{"z_min_mm", number("mm")}, {"z_max_mm", number("mm")},
                                                    {"radius_min_mm", number("mm")}, {"radius_max_mm", number("mm")},
                                                    {"points", integer()}}))}}));
}

void add_poses(api::Router& r) {
    std::vector<Property> poses;
    for (const std::string_view name : sorting::kPoseNames) {
        std::vector<Property> pose{{"joints_deg", array(number("deg"), 5)},
                                   {"gripper_mm", number("mm")},
                                   {"grip_mm", with_description(array(number("mm"), 3), "the grip point, x y z")}};
        if (name.starts_with("area_"))
            pose.push_back({"grid", object({{"rows", integer()}, {"cols", integer()}, {"pitch_mm", array(number("mm"), 2)}})});
        poses.push_back({std::string(name), object(std::move(pose))});
    }
    r.add_schema("Poses", object({{"poses", object(std::move(poses))},
                                  {"thresholds", object({{"baseline_mm", number("mm")},
                                                         {"tall_below_mm", number("mm")},
                                                         {"empty_margin_mm", number("mm")}})}}));
    r.add_schema("SortModes",
                 object({{"modes", array(object({{"number", integer()},
                                                 {"name", string()},
                                                 {"summary", string()},
                                                 {"destinations", object({{"short", string()}, {"tall", string()}})},
                                                 {"placement", text({"drop", "slot"})}}))}}));
}

void add_supply(api::Router& r) {
    r.add_schema("Supply",
                 object({{"budget_ma", with_description(integer("mA"), "what the servo supply may deliver")},
                         {"moving_ma", with_description(integer("mA"), "the servos reported moving, at their rated moving current")},
                         {"planned_peak_ma", with_description(nullable(integer("mA")), "the planned peak of the move running now or of the last one")},
                         {"measured_ma", with_description(nullable(number("mA")), "the simulator's measured draw; null on a real board")}}));
}

void add_keep_out(api::Router& r) {
    const json corner = with_description(array(number("mm"), 3), "[x, y, z] in base coordinates");
    r.add_schema("KeepOutZone", object({{"name", with_description(string(), "1..40 letters, digits, '_' or '-'")},
                                        {"min_mm", corner},
                                        {"max_mm", corner}}));
    r.add_schema("KeepOut",
                 object({{"margin_mm", with_description(number("mm"), "kept clear around the body")},
                         {"table", with_description(boolean(), "whether the links are kept off the table")},
                         {"body_radius_mm", object({{"base", number("mm")},
                                                    {"upper_arm", number("mm")},
                                                    {"forearm", number("mm")},
                                                    {"hand", number("mm")}})},
                         {"zones", array(ref("KeepOutZone"))}}));
}

void add_sim(api::Router& r) {
    r.add_schema("SimTruth",
                 object({{"time_s", number("s")},
                         {"current_ma", number("mA")},
                         {"peak_current_ma", number("mA")},
                         {"servos", array(object({{"channel", integer()}, {"position_us", number("us")},
                                                  {"commanded_us", number("us")}, {"moving", boolean()},
                                                  {"current_ma", number("mA")}}))},
                         {"joints_deg", with_description(array(number("deg"), 5),
                                                         "the true joint angles, as a protractor on the arm reads them")},
                         {"grip_point_mm", array(number("mm"), 3)},
                         {"gripper_width_mm", number("mm")},
                         {"held", with_description(nullable(integer()), "the id of the object in the jaws")},
                         {"objects", array(object({{"id", integer()}, {"name", string()}, {"height_mm", number("mm")},
                                                   {"width_mm", number("mm")}, {"place", string()},
                                                   {"location", string()}, {"slot", integer()},
                                                   {"position_mm", array(number("mm"), 3)}}))},
                         {"waiting_objects", integer()},
                         {"sensor_distance_mm", number("mm")},
                         {"board_time_ms", integer("ms")},
                         {"time_factor", number()},
                         {"line", object({{"bytes_to_host", integer()}, {"bytes_from_host", integer()},
                                          {"garbage_rate", number()}, {"drop_rate", number()}})},
                         {"ports", array(object({{"address", string()}, {"open", boolean()}}))},
                         {"unit", with_description(
                                      nullable(object({{"joints", array(object({{"offset_deg", number("deg")},
                                                                                {"scale", number()},
                                                                                {"reversed", boolean()}}),
                                                                        5)},
                                                       {"sensor", object({{"gain", number()}, {"offset_v", number("V")}})}})),
                                      "how the simulated arm differs from the config (--unit, --unit-seed); null: not at all")}}));
}

void add_firmware(api::Router& r) {
    r.add_schema("FirmwareFlash",
                 object({{"state", text({"idle", "flashing", "succeeded", "failed"})},
                         {"port", string()},
                         {"phase", with_description(text({"connecting", "writing", "verifying"}),
                                                    "avrdude's step; `percent` is of this step")},
                         {"percent", integer("%")},
                         {"baud", with_description(nullable(integer()), "the speed being tried or that answered")},
                         {"image_version", nullable(string())},
                         {"board_version", with_description(nullable(string()), "from the banner after the flash")},
                         {"started_at", nullable(string())},
                         {"finished_at", nullable(string())},
                         {"avrdude_ms", nullable(integer("ms"))},
                         {"error", nullable(object({{"code", string()}, {"message", string()}}))}}));
    r.add_schema("Firmware",
                 object({{"shipped", with_description(nullable(object({{"version", nullable(string())}, {"bytes", integer()}})),
                                                      "the image this armd flashes; null when it has none")},
                         {"shipped_error", nullable(string())},
                         {"board", with_description(nullable(object({{"version", string()}})),
                                                    "what the board's last banner said")},
                         {"flash", ref("FirmwareFlash")}}));
}

void add_sensor_calibration(api::Router& r) {
    const json point = object({{"distance_mm", number("mm")}, {"volts", number("V")}});
    r.add_schema("SweepRecord",
                 object({{"version", integer()},
                         {"at", string()},
                         {"gain", with_description(number(), "this sensor's volts over the typical curve's")},
                         {"offset_v", number("V")},
                         {"fold_mm", with_description(nullable(number("mm")),
                                                      "where the voltage peaked; null: still rising at the lowest point")},
                         {"rms_error_mm", with_description(number("mm"), "the fitted curve's distance error, far branch")},
                         {"max_error_mm", number("mm")},
                         {"arm_time_s", with_description(number("s"), "on the board's clock")},
                         {"points", array(object({{"distance_mm", number("mm")},
                                                  {"volts", number("V")},
                                                  {"fitted", with_description(boolean(), "on the far branch, in the fit")},
                                                  {"residual_v", number("V")},
                                                  {"error_mm", nullable(number("mm"))}}))}}));
    r.add_schema("GaugeCheck",
                 object({{"at", string()},
                         {"sweep_version", with_description(integer(), "the sweep in effect; 0: the typical curve")},
                         {"height_mm", number("mm")},
                         {"measured_mm", number("mm")},
                         {"error_mm", number("mm")},
                         {"distance_mm", with_description(number("mm"), "from the measure pose")},
                         {"raised", with_description(boolean(), "re-measured from higher up (near-branch reading)")},
                         {"within_tolerance", with_description(boolean(), "the error within 2 mm")}}));
    r.add_schema("SensorSweep",
                 object({{"state", text({"idle", "sweeping", "succeeded", "failed"})},
                         {"points", with_description(array(point), "read so far, nearest first")},
                         {"total", with_description(integer(), "the sweep's stops")},
                         {"record", with_description(nullable(ref("SweepRecord")), "the fit, once saved")},
                         {"baseline_mm", with_description(nullable(number("mm")), "measured again through the new curve")},
                         {"started_at", nullable(string())},
                         {"finished_at", nullable(string())},
                         {"error", nullable(object({{"code", string()}, {"message", string()}}))}}));
}


// Closed objects, so that a misspelt member fails a schema check as it fails the parser
// (programs/program.cpp).
json closed(json schema) {
    schema["additionalProperties"] = false;
    return schema;
}

// A step: one kind key, and a label.
json step_kind(std::string_view kind, json action) {
    return closed(object({{std::string(kind), std::move(action)}, optional("label", string())}));
}

json program_steps() {
    const json mm = number("mm");
    json kinds = json::array();
    kinds.push_back(step_kind("move_joints", closed(object({{"angles_deg", with_description(array(number("deg"), 5),
                                                                                            "base, shoulder, elbow, wrist, wrist_rotate")},
                                                            optional("gripper_mm", mm)}))));
    kinds.push_back(step_kind("move_pose", closed(object({{"x_mm", mm}, {"y_mm", mm}, {"z_mm", mm},
                                                          {"pitch_deg", number("deg")}, optional("roll_deg", number("deg")),
                                                          optional("path", with_description(text({"joint", "line"}),
                                                                                            "joint if absent"))}))));
    kinds.push_back(step_kind("gripper", json{{"oneOf", {closed(object({{"action", text({"open", "close"})}})),
                                                         closed(object({{"opening_mm", mm}}))}}}));
    kinds.push_back(step_kind("wait", closed(object({{"duration_s", number("s")}}))));
    kinds.push_back(step_kind("wait_ir", json{{"oneOf", {closed(object({{"below_mm", mm}, {"timeout_s", number("s")}})),
                                                         closed(object({{"above_mm", mm}, {"timeout_s", number("s")}}))}}}));
    kinds.push_back(step_kind("repeat", closed(object({{"times", integer()}, {"steps", array(ref("ProgramStep"))}}))));
    kinds.push_back(step_kind("sort_cycle", closed(object({{"mode", mode_number()}, optional("until_empty_s", number("s"))}))));
    kinds.push_back(step_kind("speed", closed(object({{"percent", number("%")}}))));
    return {{"oneOf", kinds}};
}

json torque_share() {
    return with_description(number(), "the most any servo holds along the way, unloaded, as a share of its rating");
}

json run_state() {
    return text({"running", "pausing", "paused", "stopping", "completed", "stopped", "aborted", "error", "interrupted"});
}

void add_programs(api::Router& r) {
    r.add_schema("ProgramStep", program_steps());
    r.add_schema("Program", object({{"name", string()}, {"description", string()}, {"version", integer()},
                                    {"saved_at", string()}, {"steps", array(ref("ProgramStep"))}}));
    r.add_schema("ProgramSummary", object({{"name", string()}, {"description", string()}, {"version", integer()},
                                           {"saved_at", string()}, {"step_count", integer()}}));
    r.add_schema("ProgramList", object({{"programs", array(ref("ProgramSummary"))}}));
    r.add_schema("ProgramVersions", object({{"versions", array(ref("ProgramSummary"))}}));
    r.add_schema("CheckedStep",
                 object({{"step", with_description(string(), "its address: 3.2 is the second step inside step 3")},
                         {"pass", with_description(array(integer()), "the passes of the repeats around it")},
                         {"kind", string()}, optional("label", string()), {"start_s", number("s")},
                         {"duration_s", number("s")},
                         {"exact", with_description(boolean(), "false: a sensor wait's timeout, a sort cycle's move to its measure pose")},
                         {"peak_ma", number("mA")}, {"torque_share", torque_share()}, {"torque_joint", string()},
                         {"path_mm", array(array(number("mm"), 3))},
                         {"end_angles_deg", array(number("deg"), 5)}, {"end_gripper_mm", number("mm")}}));
    r.add_schema("ProgramCheck",
                 object({{"ok", boolean()}, {"duration_s", number("s")}, {"peak_ma", number("mA")},
                         {"budget_ma", number("mA")}, {"torque_share", torque_share()}, {"torque_joint", string()},
                         {"steps", array(ref("CheckedStep"))},
                         {"failure", nullable(object({{"step", string()}, {"pass", array(integer())}, {"code", string()},
                                                      {"message", string()}, optional("zone", string()),
                                                      optional("link", string())}))}}));
    r.add_schema("RunStep", object({{"step", string()}, {"pass", array(integer())}, {"kind", string()},
                                    {"started_at", string()}, {"ended_at", nullable(string())},
                                    {"outcome", nullable(text({"done", "failed", "cancelled"}))},
                                    {"message", string()}, {"job_id", nullable(integer())}}));
    r.add_schema("ProgramRun",
                 object({{"id", integer()}, {"program", string()}, {"version", integer()}, {"state", run_state()},
                         {"step_mode", boolean()}, {"step", nullable(string())}, {"pass", array(integer())},
                         {"steps_done", integer()}, {"steps_total", integer()}, {"message", string()},
                         {"started_at", string()}, {"ended_at", nullable(string())},
                         optional("steps", with_description(array(ref("RunStep")), "GET /api/program-runs/{id} only"))}));
    r.add_schema("ProgramRunPage", object({{"runs", array(ref("ProgramRun"))}, {"total", integer()}}));
    r.add_schema("ProgramStepEvent",
                 object({{"run_id", integer()}, {"step", string()}, {"pass", array(integer())}, {"kind", string()},
                         {"event", text({"start", "end"})}, {"at", string()},
                         optional("outcome", text({"done", "failed", "cancelled"})), optional("message", string())}));
}

// What armd publishes to and takes from a broker (docs/fleet.md): the topics carry the API's own
// shapes (Status, Job, IrSample); these are the ones MQTT adds.
void add_mqtt(api::Router& r) {
    r.add_schema("MqttOutbox",
                 object({{"depth", with_description(integer(), "sorted objects not yet acknowledged by the broker")},
                         {"in_flight", with_description(integer(), "sent, waiting for the broker's PUBACK")},
                         {"delivered_total", with_description(integer(), "acknowledged since armd started")},
                         {"dropped_total", with_description(integer(), "dropped since armd started: past the outbox's bounds")},
                         {"oldest_age_s", with_description(number("s"), "the oldest undelivered object's age; 0 when none")},
                         {"last_delivery_lag_s", with_description(number("s"), "commit to PUBACK of the last delivered object")}}));
    r.add_schema("MqttState",
                 object({{"broker", with_description(string(), "the broker's URL, mqtt:// or mqtts://")},
                         {"cell", string()},
                         {"topic_prefix", string()},
                         {"page_url", with_description(nullable(string()), "where a plant's view links to this cell's page")},
                         {"connected", boolean()},
                         {"last_error", with_description(nullable(string()), "why the last connection failed or ended")},
                         {"outbox", ref("MqttOutbox")}}));
    r.add_schema("MqttObjectMessage",
                 with_description(object({{"cell", string()}, {"object", ref("SortedObject")}}),
                                  "<prefix>/<cell>/objects, QoS 1: consumers drop repeats by (cell, object.id)"));
    r.add_schema("MqttRequest",
                 with_description(object({{"id", with_description(json{{"type", json::array({"string", "integer"})}}, "echoed in the response")},
                                          {"client", with_description(string(), "the response topic's last level")},
                                          {"method", text({"GET", "POST", "PUT", "DELETE"})},
                                          {"path", with_description(string(), "a REST route, with its query")},
                                          optional("body", json::object()),
                                          optional("token", with_description(string(), "the API token, as X-Api-Key")),
                                          optional("lease_id", with_description(string(), "the control lease, as X-Lease-Id"))}),
                                  "<prefix>/<cell>/api/request"));
    r.add_schema("MqttResponse",
                 with_description(object({{"id", json{{"type", json::array({"string", "integer", "null"})}}},
                                          {"status", with_description(integer(), "the HTTP status the route answered")},
                                          optional("result", with_description(json::object(), "the route's answer body")),
                                          optional("error", json{{"$ref", "#/components/schemas/Error/properties/error"}})}),
                                  "<prefix>/<cell>/api/response/<client>"));
}

}  // namespace

void add_domain_schemas(api::Router& router) {
    add_device(router);
    add_firmware(router);
    add_sensor_calibration(router);
    add_jobs(router);
    add_arm(router);
    add_poses(router);
    add_keep_out(router);
    add_programs(router);
    add_supply(router);
    add_sim(router);
    add_mqtt(router);
    router.add_schema("Status", object({{"link", ref("Link")},
                                        {"device", ref("Device")},
                                        {"joints", array(ref("Joint"), 5)},
                                        {"gripper", ref("Gripper")},
                                        {"pose", nullable(ref("Pose"))},
                                        {"ir", with_description(nullable(ref("IrSample")), "the latest sample")},
                                        {"job", with_description(nullable(ref("Job")), "the current or last job")},
                                        {"supply", ref("Supply")},
                                        {"lease", ref("LeaseState")},
                                        {"mqtt", with_description(nullable(ref("MqttState")), "null unless armd publishes to a broker")}}));
}

}  // namespace armd::routes
