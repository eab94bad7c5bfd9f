// JSON request bodies as the server handles them: RequestContext::json() on its own, then the
// whole request pipeline (token, lease, route handler) for every route that takes a body, with a
// fresh server state per input so runs do not depend on each other. A body must never make a
// handler throw (the pipeline turns that into a 500): malformed input is the client's error.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/io_context.hpp>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/builtin_routes.hpp"
#include "api/request_pipeline.hpp"
#include "route_paths.hpp"
#include "api/server_state.hpp"

namespace {

namespace net = boost::asio;
using namespace armd::api;

constexpr const char* kToken = "fuzz-token-0123456789abcdef";
constexpr const char* kClient = "192.0.2.7";
// WebSocket sessions the state treats as authenticated, so a body's ws_session can bind.
constexpr std::uint64_t kWsSessions[] = {1, 2, 42};

[[noreturn]] void fail(const char* what, std::string_view detail) {
    std::fprintf(stderr, "request_body_fuzzer: %s: %.*s\n", what, static_cast<int>(detail.size()),
                 detail.data());
    std::abort();
}

net::io_context& io() {
    static net::io_context context;
    return context;
}

void check_json_parsing(const std::string& body) {
    RequestContext ctx(Request{.method = "POST", .target = "/api/x", .body = body});
    const auto parsed = ctx.json();
    if (parsed.ok() != nlohmann::json::accept(body)) fail("json() disagrees with accept()", body);
    const auto again = ctx.json();
    if (again.ok() != parsed.ok() || (parsed.ok() && again.value() != parsed.value()))
        fail("json() is not parsed once", body);
    if (!parsed.ok()) {
        if (parsed.error().code != "invalid_json") fail("unexpected error code", parsed.error().code);
        return;
    }
    // What a handler echoes back must survive serialisation unchanged.
    const nlohmann::json& value = *parsed.value();
    if (nlohmann::json::parse(value.dump()) != value) fail("JSON does not round-trip", body);
}

Response run_pipeline(ServerState& state, RequestContext& ctx) {
    std::optional<Response> response;
    io().restart();
    net::co_spawn(io(), handle_request(state, ctx), [&](std::exception_ptr error, Handled handled) {
        if (error) std::rethrow_exception(error);
        response = std::move(handled.response);
        io().stop();  // a lease taken arms its expiry timer; do not wait for it
    });
    io().run();
    if (!response) fail("the pipeline never answered", ctx.body());
    return std::move(*response);
}

// Selector byte: bits 0-6 pick a route that takes a body, bit 7 whether the client holds the lease.
void check_route(std::uint8_t selector, const std::string& body) {
    auto state = std::make_shared<ServerState>(io(), ServerConfig{}, kToken);
    add_builtin_routes(*state);
    state->ws_authenticated.insert(std::begin(kWsSessions), std::end(kWsSessions));

    std::vector<const Route*> with_body;
    for (const auto& route : state->router.routes())
        if (route.meta.body) with_body.push_back(&route);
    if (with_body.empty()) return;
    const Route& route = *with_body[(selector & 0x7F) % with_body.size()];

    Request request{.method = route.method, .target = armd::fuzz::concrete_path(route.pattern),
                    .headers = {{"x-api-key", kToken}, {"content-type", "application/json"}},
                    .body = body, .client_address = kClient};
    if (selector & 0x80) {
        auto lease = state->lease.take("fuzz", std::nullopt, std::nullopt,
                                       ControlLease::Clock::now());
        if (!lease) fail("a free lease could not be taken", lease.error().message);
        request.headers.emplace_back("x-lease-id", lease->id);
    }
    RequestContext ctx(std::move(request));
    const Response response = run_pipeline(*state, ctx);
    if (response.status >= 500)
        fail(("a body made " + route.method + " " + route.pattern + " answer " +
              std::to_string(response.status)).c_str(), body);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
    check_json_parsing(body);
    check_route(data[0], body);
    return 0;
}
