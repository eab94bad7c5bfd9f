// POST /api/connection (connect to a URL) and DELETE /api/connection.
#include "api/schema.hpp"
#include "routes/body.hpp"
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

using namespace std::chrono_literals;

const api::BodySpec kConnect{{{.name = "url", .type = api::FieldType::string, .required = true, .minimum = 1,
                               .description = "port path, pty or tcp://host:port"}}};

// Answers once the handshake is done or after a short wait, with the link as it then is: a
// board that needs its bootloader's seconds shows "connecting" and reports later on `link`.
awaitable<api::Response> connect(Domain& d, api::RequestContext& ctx) {
    const std::string url = ctx.body_fields().string("url");
    if (auto done = co_await d.connect(url); !done) co_return domain_error(done.error());
    (void)co_await d.device->wait_ready(3s);
    co_return api::json_response(link_json(d.device->state(), d.device_url));
}

api::Response disconnect(Domain& d) {
    if (auto done = d.disconnect(); !done) return domain_error(done.error());
    return api::json_response(link_json(d.device->state(), d.device_url));
}

}  // namespace

void add_connection_routes(api::Server& server, Domain& d) {
    const json link = api::schema::ref("Link");
    server.router().add("POST", "/api/connection",
                        {.summary = "Connect to the board at a URL", .access = api::Access::control,
                         .body = kConnect, .response_schema = link,
                         .errors = {{409, {"job_running", "flash_running"}},
                                    {422, {"open_failed", "bad_url", "connect_failed", "link_down"}}}},
                        api::Handler([&d](api::RequestContext& ctx) { return connect(d, ctx); }));
    server.router().add("DELETE", "/api/connection",
                        {.summary = "Close the link to the board", .access = api::Access::control,
                         .response_schema = link, .errors = {{409, {"job_running", "flash_running"}}}},
                        api::SyncHandler([&d](api::RequestContext&) { return disconnect(d); }));
}

}  // namespace armd::routes
