#include "api/builtin_routes.hpp"

#include <nlohmann/json.hpp>

#include "api/openapi.hpp"
#include "api/schema.hpp"
#include "api/server_state.hpp"

namespace armd::api {
namespace {

using nlohmann::json;
using Clock = ControlLease::Clock;

const BodySpec kTakeLease{
    .fields = {{.name = "holder", .type = FieldType::string, .description = "a name others see"},
               {.name = "ws_session", .type = FieldType::integer, .minimum = 0,
                .description = "bind to this WebSocket: its messages renew, its close releases"}},
    .optional = true};

// The server's own shapes: the lease, and the WebSocket protocol's messages (docs/api.md).
void add_builtin_schemas(Router& router) {
    using namespace schema;
    router.add_schema("LeaseState", object({{"held", boolean()},
                                            {"timeout_ms", integer("ms")},
                                            optional("holder", string()),
                                            optional("expires_in_ms", integer("ms"))}));
    router.add_schema("ws.lease", topic_message("lease", ref("LeaseState")));
    router.add_schema("ws.client.auth", typed_message("auth", {optional("token", string())}));
    const json topics = array(string());
    router.add_schema("ws.client.subscribe",
                      typed_message("subscribe", {{"topics", topics}, optional("max_rate_hz", number("Hz"))}));
    router.add_schema("ws.client.unsubscribe", typed_message("unsubscribe", {{"topics", topics}}));
    router.add_schema("ws.reply.auth_ok",
                      typed_message("auth_ok", {{"session", integer()}, {"access", text({"token", "read"})}}));
    router.add_schema("ws.reply.subscribed", typed_message("subscribed", {{"topics", topics}, {"unknown", topics}}));
    router.add_schema("ws.reply.unsubscribed", typed_message("unsubscribed", {{"topics", topics}}));
    router.add_schema("ws.reply.error", typed_message("error", {{"code", string()}, {"message", string()}}));
}

// The body is optional: an empty one takes the lease with the client address as the label.
Response take_lease(ServerState& state, RequestContext& ctx) {
    const Body& body = ctx.body_fields();
    std::string label = ctx.client_address();
    if (const auto holder = body.optional_string("holder")) label = *holder + " (" + ctx.client_address() + ")";
    std::optional<std::uint64_t> ws_session;
    if (const auto session = body.optional_integer("ws_session")) {
        ws_session = static_cast<std::uint64_t>(*session);
        if (!state.ws_authenticated.contains(*ws_session)) {
            return error_response(422, make_field_error("unprocessable", "ws_session",
                                                        "ws_session is not an authenticated WebSocket session"));
        }
    }
    auto taken = state.lease.take(label, ws_session, ctx.header("x-lease-id"), Clock::now());
    if (!taken) return error_response(409, taken.error().code, taken.error().message,
                                      state.lease_json());
    state.watch_lease();
    return json_response({{"lease_id", taken->id}, {"state", state.lease_json()}});
}

Response release_lease(ServerState& state, RequestContext& ctx) {
    const auto id = ctx.header("x-lease-id");
    if (!id || !state.lease.release(*id, Clock::now())) {
        return error_response(409, "conflict", "this client does not hold the control lease");
    }
    return no_content();
}

Response metrics_text(ServerState& state) {
    Response response;
    response.content_type = "text/plain; version=0.0.4; charset=utf-8";
    response.body = state.metrics.exposition();
    return response;
}

}  // namespace

void add_builtin_routes(ServerState& state) {
    using namespace schema;
    Router& router = state.router;
    add_builtin_schemas(router);
    router.add("GET", "/api/lease",
               {.summary = "Who holds the control lease", .access = Access::public_read,
                .response_schema = ref("LeaseState")},
               SyncHandler([&state](RequestContext&) { return json_response(state.lease_json()); }));
    router.add("POST", "/api/lease",
               {.summary = "Take (or renew, with X-Lease-Id) the control lease",
                .access = Access::token, .body = kTakeLease,
                .response_schema = object({{"lease_id", string()}, {"state", ref("LeaseState")}}),
                .errors = {{409, {"lease_held"}}, {422, {"unprocessable"}}}},
               SyncHandler([&state](RequestContext& ctx) { return take_lease(state, ctx); }));
    router.add("DELETE", "/api/lease",
               {.summary = "Release the control lease (X-Lease-Id)", .access = Access::token,
                .success_status = 204, .errors = {{409, {"conflict"}}}},
               SyncHandler([&state](RequestContext& ctx) { return release_lease(state, ctx); }));
    router.add("GET", "/api/openapi.json",
               {.summary = "This document", .access = Access::open,
                .response_schema = object({{"openapi", constant("3.1.0")}, {"info", map_of(json::object())},
                                           {"paths", map_of(json::object())}, {"components", map_of(json::object())}})},
               SyncHandler([&state](RequestContext&) {
                   return json_response(openapi_document(
                       state.router, {.public_reads = state.config.public_reads,
                                      .tls = state.config.tls.has_value()}));
               }));
    // For a container's health check or a load balancer: needs no token and says nothing but
    // that the server is answering; the arm's state is /api/status's.
    router.add("GET", "/api/health",
               {.summary = "The server is answering", .access = Access::open,
                .response_schema = object({{"status", constant("ok")}})},
               SyncHandler([](RequestContext&) { return json_response({{"status", "ok"}}); }));
    router.add("GET", "/metrics",
               {.summary = "Prometheus text exposition", .access = Access::public_read,
                .response_schema = string(), .content_type = "text/plain"},
               SyncHandler([&state](RequestContext&) { return metrics_text(state); }));
}

}  // namespace armd::api
