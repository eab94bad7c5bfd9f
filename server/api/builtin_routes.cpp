#include "api/builtin_routes.hpp"

#include <nlohmann/json.hpp>

#include "api/openapi.hpp"
#include "api/server_state.hpp"

namespace armd::api {
namespace {

using nlohmann::json;
using Clock = ControlLease::Clock;

const json kLeaseState = {
    {"type", "object"},
    {"properties",
     {{"held", {{"type", "boolean"}}},
      {"holder", {{"type", "string"}}},
      {"expires_in_ms", {{"type", "integer"}}},
      {"timeout_ms", {{"type", "integer"}}}}}};

const json kTakeLeaseRequest = {
    {"type", "object"},
    {"properties",
     {{"holder", {{"type", "string"}, {"description", "a name others see"}}},
      {"ws_session",
       {{"type", "integer"},
        {"description", "bind to this WebSocket: its messages renew, its close releases"}}}}}};

const json kTakeLeaseResponse = {
    {"type", "object"},
    {"properties", {{"lease_id", {{"type", "string"}}}, {"state", kLeaseState}}}};

// The body is optional: an empty one takes the lease with the client address as the label.
Response take_lease(ServerState& state, RequestContext& ctx) {
    std::string label = ctx.client_address();
    std::optional<std::uint64_t> ws_session;
    if (!ctx.body().empty()) {
        auto body = ctx.json();
        if (!body) return error_response(body.error());
        const json& request = *body.value();
        if (request.contains("holder") && request["holder"].is_string()) {
            label = request["holder"].get<std::string>() + " (" + ctx.client_address() + ")";
        }
        if (request.contains("ws_session")) {
            if (!request["ws_session"].is_number_unsigned() ||
                !state.ws_authenticated.contains(request["ws_session"].get<std::uint64_t>())) {
                return error_response(422, "unprocessable",
                                      "ws_session is not an authenticated WebSocket session");
            }
            ws_session = request["ws_session"].get<std::uint64_t>();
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
    Router& router = state.router;
    router.add("GET", "/api/lease",
               {.summary = "Who holds the control lease", .access = Access::public_read,
                .response_schema = kLeaseState},
               SyncHandler([&state](RequestContext&) { return json_response(state.lease_json()); }));
    router.add("POST", "/api/lease",
               {.summary = "Take (or renew, with X-Lease-Id) the control lease",
                .access = Access::token, .request_schema = kTakeLeaseRequest, .body_optional = true,
                .response_schema = kTakeLeaseResponse},
               SyncHandler([&state](RequestContext& ctx) { return take_lease(state, ctx); }));
    router.add("DELETE", "/api/lease",
               {.summary = "Release the control lease (X-Lease-Id)", .access = Access::token,
                .success_status = 204},
               SyncHandler([&state](RequestContext& ctx) { return release_lease(state, ctx); }));
    router.add("GET", "/api/openapi.json",
               {.summary = "This document", .access = Access::open,
                .response_schema = {{"type", "object"}}},
               SyncHandler([&state](RequestContext&) {
                   return json_response(openapi_document(
                       state.router, {.public_reads = state.config.public_reads}));
               }));
    router.add("GET", "/metrics",
               {.summary = "Prometheus text exposition", .access = Access::public_read},
               SyncHandler([&state](RequestContext&) { return metrics_text(state); }));
}

}  // namespace armd::api
