// POST /api/estop (any authenticated client) and POST /api/estop/reset (the lease holder).
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

const json kEstopSchema = {{"type", "object"},
                           {"properties", {{"device", {{"type", "object"}}}, {"job", {{"type", {"object", "null"}}}}}}};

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
    server.router().add("POST", "/api/estop",
                        {.summary = "Emergency stop: motion stops, a running job aborts",
                         .access = api::Access::emergency, .response_schema = kEstopSchema},
                        api::Handler([&d](api::RequestContext&) { return estop(d); }));
    server.router().add("POST", "/api/estop/reset",
                        {.summary = "Clear the emergency stop", .access = api::Access::control,
                         .response_schema = kEstopSchema},
                        api::Handler([&d](api::RequestContext&) { return reset(d); }));
}

}  // namespace armd::routes
