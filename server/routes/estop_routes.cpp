// POST /api/estop (any authenticated client) and POST /api/estop/reset (the lease holder).
#include "api/schema.hpp"
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

awaitable<api::Response> estop(Domain& d) {
    auto stopped = co_await d.sorting->emergency_stop();
    if (!stopped) co_return domain_error(stopped.error());
    const auto& job = *stopped;
    co_return api::json_response({{"device", device_json(d.device->state())}, {"job", job ? job_json(*job) : json(nullptr)}});
}

awaitable<api::Response> reset(Domain& d) {
    auto cleared = co_await d.device->clear_alarm();
    if (!cleared) co_return domain_error(cleared.error());
    co_return api::json_response({{"device", device_json(d.device->state())}});
}

}  // namespace

void add_estop_routes(api::Server& server, Domain& d) {
    using namespace api::schema;
    const std::vector<api::ErrorSpec> device_errors = {{422, {"link_down", "board_reset", "stopped", "locked"}},
                                                       {503, {"timeout"}}};
    server.router().add("POST", "/api/estop",
                        {.summary = "Emergency stop: motion stops, a running job aborts",
                         .access = api::Access::emergency,
                         .response_schema = object({{"device", ref("Device")},
                                                    {"job", with_description(nullable(ref("Job")), "the aborted job")}}),
                         .errors = device_errors},
                        api::Handler([&d](api::RequestContext&) { return estop(d); }));
    server.router().add("POST", "/api/estop/reset",
                        {.summary = "Clear the emergency stop", .access = api::Access::control,
                         .response_schema = object({{"device", ref("Device")}}), .errors = device_errors},
                        api::Handler([&d](api::RequestContext&) { return reset(d); }));
}

}  // namespace armd::routes
