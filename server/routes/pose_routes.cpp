// GET /api/poses, POST /api/poses/{name}/teach, POST /api/calibration/baseline.
#include "api/schema.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

api::Response teach(Domain& d, api::RequestContext& ctx) {
    auto taught = d.sorting->teach_pose(ctx.param("name"));
    if (!taught) return domain_error(taught.error());
    return api::json_response(json(d.sorting->poses_json()));
}

awaitable<api::Response> baseline(Domain& d) {
    auto measured = co_await d.sorting->calibrate_baseline();
    if (!measured) co_return domain_error(measured.error());
    co_return api::json_response({{"baseline_mm", *measured * 1000}});
}

}  // namespace

void add_pose_routes(api::Server& server, Domain& d) {
    using namespace api::schema;
    auto& r = server.router();
    const std::vector<api::ErrorSpec> config_errors = {
        {409, {"job_running", "motion_running"}}, {500, {"config_unwritable", "config_unreadable", "config_syntax"}}};
    r.add("GET", "/api/poses",
          {.summary = "Taught poses (joints and grip point) and the thresholds", .access = api::Access::public_read,
           .response_schema = ref("Poses")},
          api::SyncHandler([&d](api::RequestContext&) { return api::json_response(json(d.sorting->poses_json())); }));
    r.add("POST", "/api/poses/{name}/teach",
          {.summary = "Set a pose from the arm's current joints and save the config", .access = api::Access::control,
           .response_schema = ref("Poses"),
           .errors = with(config_errors, {{404, {"unknown_pose"}}, {422, {"position_unknown", "link_down", "invalid_config"}}})},
          api::SyncHandler([&d](api::RequestContext& ctx) { return teach(d, ctx); }));
    r.add("POST", "/api/calibration/baseline",
          {.summary = "Measure the empty sorting area and save it as the baseline", .access = api::Access::control,
           .response_schema = object({{"baseline_mm", number("mm")}}),
           .errors = with(config_errors, {{422, {"baseline_out_of_range", "baseline_too_close", "sensor_noisy",
                                                 "sensor_stuck", "ambiguous_reading", "link_down", "stopped", "keep_out",
                                                 "invalid_settings"}},
                                          {503, {"timeout"}}})},
          api::Handler([&d](api::RequestContext&) { return baseline(d); }));
}

}  // namespace armd::routes
