#include "api/request_pipeline.hpp"

#include <boost/asio/as_tuple.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <nlohmann/json.hpp>

#include "api/api_token.hpp"
#include "api/host_policy.hpp"
#include "api/origin_policy.hpp"
#include "api/server_state.hpp"
#include "common/log.hpp"

namespace armd::api {
namespace {

namespace net = boost::asio;
using Clock = std::chrono::steady_clock;

bool needs_token(Access access, bool public_reads) {
    return access != Access::open && !(access == Access::public_read && public_reads);
}

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& item : items) {
        if (!out.empty()) out += ", ";
        out += item;
    }
    return out;
}

Response unmatched(ServerState& state, RequestContext& ctx, const Router::Match& match) {
    if (!match.allowed.empty()) {
        Response response = error_response(405, "method_not_allowed",
                                           ctx.method() + " is not supported here");
        response.set_header("Allow", join(match.allowed));
        return response;
    }
    const bool page = (ctx.method() == "GET" || ctx.method() == "HEAD") &&
                      !ctx.path().starts_with("/api/") && state.static_files;
    if (page) return state.static_files->serve(ctx.path(), ctx.header("if-none-match"));
    return error_response(404, "not_found", "no route for " + std::string(ctx.path()));
}

Response too_many() {
    Response response = error_response(429, "too_many_requests",
                                        "too many bad tokens from this address; try again later");
    response.set_header("Retry-After", "60");
    return response;
}

// nullopt: authenticated (or no token presented); else the answer to send.
net::awaitable<std::optional<Response>> authenticate(ServerState& state, RequestContext& ctx) {
    const auto token = presented_token(ctx.header("x-api-key"), ctx.header("authorization"));
    if (!token) co_return std::nullopt;
    const auto& address = ctx.client_address();
    if (state.throttle.blocked(address, Clock::now())) co_return too_many();
    if (token_equals(*token, state.token)) {
        state.throttle.record_success(address);
        ctx.set_authenticated(true);
        co_return std::nullopt;
    }
    const auto delay = state.throttle.record_failure(address, *token, Clock::now());
    log::warn("auth.bad_token", {{"client", address}, {"delay_ms", delay.count()}});
    if (delay.count() > 0) {
        net::steady_timer timer(state.io, delay);
        co_await timer.async_wait(net::as_tuple(net::use_awaitable));
    }
    if (state.throttle.blocked(address, Clock::now())) co_return too_many();
    co_return error_response(401, "unauthorized", "wrong API token");
}

std::optional<Response> check_lease(ServerState& state, RequestContext& ctx, Access access) {
    const auto id = ctx.header("x-lease-id");
    if (id && ctx.authenticated() && state.lease.renew(*id, Clock::now())) {
        ctx.set_lease_id(std::string(*id));
    }
    if (access != Access::control) return std::nullopt;
    switch (state.lease.check(id, Clock::now())) {
        case ControlLease::Verdict::granted: return std::nullopt;
        case ControlLease::Verdict::required:
            return error_response(403, "lease_required",
                                  "take the control lease first (POST /api/lease)");
        case ControlLease::Verdict::held_by_other:
            return error_response(409, "lease_held", "another client holds the control lease",
                                  state.lease_json());
    }
    return std::nullopt;
}

std::optional<Response> check_origin(ServerState& state, RequestContext& ctx) {
    if (is_state_changing(ctx.method()) &&
        !origin_allowed(ctx.header("origin"), ctx.header("host").value_or(""), ctx.secure(),
                        state.config.allowed_origins)) {
        return error_response(403, "forbidden_origin", "requests from this Origin are refused");
    }
    return std::nullopt;
}

net::awaitable<Response> run_handler(const Route& route, RequestContext& ctx) {
    std::optional<std::string> failure;
    try {
        Response response = co_await route.handler(ctx);
        co_return response;
    } catch (const std::exception& e) {
        failure = e.what();
    }
    log::error("http.handler_failed", {{"route", route.pattern}, {"error", *failure}});
    co_return error_response(500, "internal", "the server failed to handle this request");
}

// The declared body, checked field by field into ctx; the 400 naming the field when it is wrong.
std::optional<Response> parse_body(const Route& route, RequestContext& ctx) {
    if (!route.meta.body) return std::nullopt;
    auto body = route.meta.body->parse(ctx.body());
    if (!body) return error_response(400, body.error());
    ctx.set_body_fields(std::move(body).value());
    return std::nullopt;
}

Response unknown_host(std::string_view host) {
    return error_response(421, "unknown_host",
                          "this server does not answer to the name \"" + std::string(host) +
                              "\"; start it with --allow-host for that name");
}

// A plain-HTTP request on a port that speaks HTTPS. A browser following an old http: link is
// sent on (GET, HEAD without a token); anything else is refused rather than redirected, so a
// script learns at once that its token went out in clear text instead of silently resending it.
Response plain_http_on_tls(RequestContext& ctx) {
    const auto host = ctx.header("host");
    const std::string_view target = ctx.target();
    const bool navigation = (ctx.method() == "GET" || ctx.method() == "HEAD") &&
                            !presented_token(ctx.header("x-api-key"), ctx.header("authorization"));
    if (!navigation || !host || host->empty() || !target.starts_with('/')) {
        return error_response(400, "https_required", "this server speaks HTTPS only: use https://");
    }
    const std::string location = "https://" + std::string(*host) + std::string(target);
    Response response = error_response(308, "https_required", "moved to " + location);
    response.set_header("Location", location);
    return response;
}

}  // namespace

net::awaitable<Handled> handle_request(ServerState& state, RequestContext& ctx) {
    if (const auto host = ctx.header("host"); !host_allowed(host, state.config.allowed_hosts))
        co_return Handled{unknown_host(*host), "unknown_host"};
    if (state.config.tls && !ctx.secure()) co_return Handled{plain_http_on_tls(ctx), "plain_http"};
    auto match = state.router.match(ctx.method(), ctx.path());
    if (!match.route) {
        const bool is_static = match.allowed.empty() && !ctx.path().starts_with("/api/");
        co_return Handled{unmatched(state, ctx, match), is_static ? "static" : "unmatched"};
    }
    const Route& route = *match.route;
    if (auto refused = check_origin(state, ctx)) co_return Handled{std::move(*refused), route.pattern};
    std::optional<Response> unauthenticated = co_await authenticate(state, ctx);
    if (unauthenticated) co_return Handled{std::move(*unauthenticated), route.pattern};
    if (needs_token(route.meta.access, state.config.public_reads) && !ctx.authenticated()) {
        co_return Handled{error_response(401, "unauthorized",
                                         "this route needs the API token "
                                         "(X-Api-Key or Authorization: Bearer)"),
                          route.pattern};
    }
    if (auto refused = check_lease(state, ctx, route.meta.access)) {
        co_return Handled{std::move(*refused), route.pattern};
    }
    if (auto refused = parse_body(route, ctx)) co_return Handled{std::move(*refused), route.pattern};
    ctx.set_params(std::move(match.params));
    // co_await stays out of aggregate initialisers: GCC 12 mis-destroys such temporaries.
    Response response = co_await run_handler(route, ctx);
    co_return Handled{std::move(response), route.pattern};
}

}  // namespace armd::api
