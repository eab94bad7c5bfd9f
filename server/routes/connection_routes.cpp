// POST /api/connection (connect to a URL) and DELETE /api/connection.
#include "routes/body.hpp"
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

using namespace std::chrono_literals;

const json kConnectSchema = {{"type", "object"},
                             {"required", {"url"}},
                             {"properties", {{"url", {{"type", "string"}, {"description", "port path, pty or tcp://host:port"}}}}}};
const json kLinkSchema = {{"type", "object"},
                          {"properties", {{"state", {{"type", "string"}}}, {"url", {{"type", "string"}}}, {"message", {{"type", "string"}}}}}};

// Answers once the handshake is done or after a short wait, with the link as it then is: a
// board that needs its bootloader's seconds shows "connecting" and reports later on `link`.
awaitable<api::Response> connect(Domain& d, api::RequestContext& ctx) {
    auto body = body_object(ctx);
    if (!body) co_return domain_error(body.error());
    auto url = required_string(**body, "url");
    if (!url) co_return bad_request(url.error());
    if (url->empty()) co_return bad_request(field_error("url", "must not be empty"));
    if (auto done = co_await d.connect(*url); !done) co_return domain_error(done.error());
    (void)co_await d.device->wait_ready(3s);
    co_return api::json_response(link_json(d.device->state(), d.device_url));
}

api::Response disconnect(Domain& d) {
    if (auto done = d.disconnect(); !done) return domain_error(done.error());
    return api::json_response(link_json(d.device->state(), d.device_url));
}

}  // namespace

void add_connection_routes(api::Server& server, Domain& d) {
    server.router().add("POST", "/api/connection",
                        {.summary = "Connect to the board at a URL", .access = api::Access::control,
                         .request_schema = kConnectSchema, .response_schema = kLinkSchema},
                        api::Handler([&d](api::RequestContext& ctx) { return connect(d, ctx); }));
    server.router().add("DELETE", "/api/connection",
                        {.summary = "Close the link to the board", .access = api::Access::control,
                         .response_schema = kLinkSchema},
                        api::SyncHandler([&d](api::RequestContext&) { return disconnect(d); }));
}

}  // namespace armd::routes
