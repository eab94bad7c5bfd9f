// The IR sensor's calibration: GET /api/calibration/sensor (the sweep, the curve in effect beside
// the typical one, every saved sweep); POST /api/calibration/sensor/sweep starts a sweep over the
// empty sorting area, its points on the `sensor_sweep` topic as they are read; POST
// /api/calibration/sensor/check measures a gauge block of known height as a sort would.
#include <cmath>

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

// What commissioning aims for in every height a sort records (docs/commissioning.md).
constexpr double kHeightToleranceMm = 2.0;

json check_json(const calibration::GaugeCheck& check) {
    json out = calibration::gauge_check_json(check);
    out["within_tolerance"] = std::abs(check.error_m() * 1000) <= kHeightToleranceMm;
    return out;
}

json sensor_calibration_json(const Domain& d) {
    const auto& section = d.sensor_calibrator->section();
    json history = json::array();
    for (const auto& record : section.history) history.push_back(json(calibration::sweep_record_json(record)));
    json checks = json::array();
    for (const auto& check : section.checks) checks.push_back(check_json(check));
    return {{"version", section.latest_version()},
            {"gain", section.gain ? json(*section.gain) : json(nullptr)},
            {"offset_v", section.gain ? json(section.offset_v) : json(nullptr)},
            {"typical", curve_json(d.sensor_calibrator->typical().curve)},
            {"curve", curve_json(d.sensor.curve)},
            {"ambiguous_below_mm", d.sensor.curve.ambiguous_below_m() * 1000},
            {"sweep", sweep_json(d.sensor_calibrator->status())},
            {"history", history},
            {"checks", checks}};
}

boost::asio::awaitable<api::Response> check_gauge(Domain& d, api::RequestContext& ctx) {
    if (d.firmware->busy()) co_return domain_error(make_error("flash_running", "the board is being flashed"));
    const double height_mm = ctx.body_fields().number("height_mm");
    auto checked = co_await d.sensor_calibrator->check_gauge(height_mm / 1000);
    if (!checked) co_return domain_error(checked.error());
    co_return api::json_response(check_json(*checked));
}

const api::BodySpec kGauge{{{.name = "height_mm", .type = api::FieldType::number, .required = true, .minimum = 1,
                             .maximum = 150, .unit = "mm", .description = "the gauge block's height, as measured by hand"}}};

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
                                      {"history", array(ref("SweepRecord"))},
                                      {"checks", array(ref("GaugeCheck"))}})},
          api::SyncHandler([&d](api::RequestContext&) { return api::json_response(sensor_calibration_json(d)); }));
    r.add("POST", "/api/calibration/sensor/sweep",
          {.summary = "Sweep the sensor over the empty sorting area, fit its curve, put it in effect, save it and "
                      "measure the baseline again; points on `sensor_sweep`",
           .access = api::Access::control, .response_schema = ref("SensorSweep"), .success_status = 202,
           .errors = {{409, {"sweep_running", "job_running", "flash_running"}}, {422, {"sweep_too_short"}}}},
          api::SyncHandler([&d](api::RequestContext&) { return start_sweep(d); }));
    r.add("POST", "/api/calibration/sensor/check",
          {.summary = "Measure a gauge block of known height on the sorting area as a sort would, and keep the check",
           .access = api::Access::control, .body = kGauge, .response_schema = ref("GaugeCheck"),
           .errors = with(motion_errors(), {{409, {"sweep_running", "flash_running"}},
                                            {422, {"gauge_not_seen", "gauge_untrusted"}},
                                            {500, {"config_unwritable", "config_unreadable", "config_syntax"}}})},
          api::Handler([&d](api::RequestContext& ctx) { return check_gauge(d, ctx); }));
}

}  // namespace armd::routes
