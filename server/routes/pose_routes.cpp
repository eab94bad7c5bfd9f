// GET /api/poses, POST /api/poses/{name}/teach, POST /api/calibration/baseline.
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
    auto& r = server.router();
    r.add("GET", "/api/poses",
          {.summary = "Taught poses (joints and grip point) and the thresholds", .access = api::Access::public_read,
           .response_schema = {{"type", "object"}}},
          api::SyncHandler([&d](api::RequestContext&) { return api::json_response(json(d.sorting->poses_json())); }));
    r.add("POST", "/api/poses/{name}/teach",
          {.summary = "Set a pose from the arm's current joints and save the config", .access = api::Access::control,
           .response_schema = {{"type", "object"}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return teach(d, ctx); }));
    r.add("POST", "/api/calibration/baseline",
          {.summary = "Measure the empty sorting area and save it as the baseline", .access = api::Access::control,
           .response_schema = {{"type", "object"}, {"properties", {{"baseline_mm", {{"type", "number"}}}}}}},
          api::Handler([&d](api::RequestContext&) { return baseline(d); }));
}

}  // namespace armd::routes
