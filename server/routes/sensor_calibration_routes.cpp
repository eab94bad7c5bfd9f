// The IR sensor's calibration: GET /api/calibration/sensor (the sweep, the curve in effect beside
// the typical one, every saved sweep); POST /api/calibration/sensor/sweep starts a sweep over the
// empty sorting area, its points on the `sensor_sweep` topic as they are read.
#include "api/schema.hpp"
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using nlohmann::json;

namespace {

json curve_json(const sensor::IrCurve& curve) {
    json out = json::array();
    for (const auto& p : curve.points()) out.push_back({p.distance_m * 1000, p.volts});
    return out;
}

json sensor_calibration_json(const Domain& d) {
    const auto& section = d.sensor_calibrator->section();
    json history = json::array();
    for (const auto& record : section.history) history.push_back(json(calibration::sweep_record_json(record)));
    return {{"version", section.latest_version()},
            {"gain", section.gain ? json(*section.gain) : json(nullptr)},
            {"offset_v", section.gain ? json(section.offset_v) : json(nullptr)},
            {"typical", curve_json(d.sensor_calibrator->typical().curve)},
            {"curve", curve_json(d.sensor.curve)},
            {"ambiguous_below_mm", d.sensor.curve.ambiguous_below_m() * 1000},
            {"sweep", sweep_json(d.sensor_calibrator->status())},
            {"history", history}};
}

api::Response start_sweep(Domain& d) {
    if (d.firmware->busy()) return domain_error(make_error("flash_running", "the board is being flashed"));
    if (auto started = d.sensor_calibrator->start(); !started) return domain_error(started.error());
    return api::json_response(sweep_json(d.sensor_calibrator->status()), 202);
}

}  // namespace

void add_sensor_calibration_routes(api::Server& server, Domain& d) {
    using namespace api::schema;
    auto& r = server.router();
    const json curve = with_description(array(array(number(), 2)), "[distance_mm, volts] pairs by distance");
    r.add("GET", "/api/calibration/sensor",
          {.summary = "The IR sensor's sweep, the curve in effect beside the typical one, and every saved sweep",
           .access = api::Access::public_read,
           .response_schema = object({{"version", integer()},
                                      {"gain", with_description(nullable(number()), "null: never swept")},
                                      {"offset_v", nullable(number("V"))},
                                      {"typical", curve},
                                      {"curve", curve},
                                      {"ambiguous_below_mm", number("mm")},
                                      {"sweep", ref("SensorSweep")},
                                      {"history", array(ref("SweepRecord"))}})},
          api::SyncHandler([&d](api::RequestContext&) { return api::json_response(sensor_calibration_json(d)); }));
    r.add("POST", "/api/calibration/sensor/sweep",
          {.summary = "Sweep the sensor over the empty sorting area, fit its curve, put it in effect, save it and "
                      "measure the baseline again; points on `sensor_sweep`",
           .access = api::Access::control, .response_schema = ref("SensorSweep"), .success_status = 202,
           .errors = {{409, {"sweep_running", "job_running", "flash_running"}}, {422, {"sweep_too_short"}}}},
          api::SyncHandler([&d](api::RequestContext&) { return start_sweep(d); }));
}

}  // namespace armd::routes
