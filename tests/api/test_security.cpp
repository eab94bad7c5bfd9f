// Auth, Origin and the control lease over real sockets.
#include <gtest/gtest.h>

#include "api/host_policy.hpp"
#include "test_client.hpp"
#include "test_server.hpp"

namespace armd::api::test {
namespace {

const Headers kAuth{{"X-Api-Key", kToken}};

struct AuthCase {
    const char* name;
    Headers headers;
    std::string query;
    int status;
};

TEST(Auth, TokenTable) {
    TestServer ts;
    const std::string wrong(64, 'f');
    const std::vector<AuthCase> cases{
        {"no token", {}, "", 401},
        {"wrong X-Api-Key", {{"X-Api-Key", wrong}}, "", 401},
        {"wrong Bearer", {{"Authorization", "Bearer " + wrong}}, "", 401},
        {"token in query is ignored", {}, std::string("?token=") + kToken, 401},
        {"api_key in query is ignored", {}, std::string("?api_key=") + kToken, 401},
        {"Basic is not Bearer", {{"Authorization", std::string("Basic ") + kToken}}, "", 401},
        {"X-Api-Key", {{"X-Api-Key", kToken}}, "", 200},
        {"Bearer", {{"Authorization", std::string("Bearer ") + kToken}}, "", 200},
    };
    for (const auto& c : cases) {
        auto reply = http_request(ts.port(), "POST", "/api/echo" + c.query, c.headers, "{}");
        EXPECT_EQ(reply.status, c.status) << c.name;
        if (c.status == 401) {
            EXPECT_EQ(reply.error_code(), "unauthorized") << c.name;
        }
    }
}

TEST(Auth, PublicReadsOpenOnlyReadRoutes) {
    ServerConfig config = test_config();
    config.public_reads = true;
    TestServer ts(config);
    auto read = http_request(ts.port(), "GET", "/api/echo/1");
    EXPECT_EQ(read.status, 200);
    EXPECT_EQ(read.json()["authenticated"], false);
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/echo", {}, "{}").status, 401);
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/estop").status, 401);

    TestServer closed;
    EXPECT_EQ(http_request(closed.port(), "GET", "/api/echo/1").status, 401);
    EXPECT_EQ(http_request(closed.port(), "GET", "/api/openapi.json").status, 200);
    const auto health = http_request(closed.port(), "GET", "/api/health");
    EXPECT_EQ(health.status, 200);
    EXPECT_EQ(health.json(), nlohmann::json({{"status", "ok"}}));
}

TEST(Auth, RepeatedBadTokensAreSlowedThenRefusedPerAddress) {
    ServerConfig config = test_config();
    config.auth_throttle = {.free_failures = 1, .base_delay = 100ms, .max_delay = 1s,
                            .block_after = 3, .decay = std::chrono::minutes(10)};
    TestServer ts(config);
    auto bad = [](char digit) { return Headers{{"X-Api-Key", std::string(64, digit)}}; };
    auto timed = [&](const Headers& headers) {
        const auto start = std::chrono::steady_clock::now();
        auto reply = http_request(ts.port(), "GET", "/api/echo/1", headers);
        return std::pair{reply.status, std::chrono::steady_clock::now() - start};
    };
    EXPECT_EQ(timed(bad('0')).first, 401);
    auto [second, second_took] = timed(bad('1'));
    EXPECT_EQ(second, 401);
    EXPECT_GE(second_took, 100ms);  // the server waited before answering
    EXPECT_EQ(timed(bad('2')).first, 429);
    // Blocked means blocked: the right token from this address is refused too, for now.
    auto blocked = http_request(ts.port(), "GET", "/api/echo/1", kAuth);
    EXPECT_EQ(blocked.status, 429);
    EXPECT_EQ(blocked.error_code(), "too_many_requests");
    EXPECT_FALSE(blocked.header("retry-after").empty());
    // Another address is unaffected.
    EXPECT_EQ(http_request(ts.port(), "GET", "/api/echo/1", kAuth, "", "127.0.0.2").status, 200);
}

// A page left open with an old token polls with it for hours: that is one guess, not thousands,
// and the operator's right token from the same address keeps working.
TEST(Auth, AStaleTokenPolledOverAndOverLocksNobodyOut) {
    ServerConfig config = test_config();
    config.auth_throttle = {.free_failures = 1, .base_delay = 100ms, .max_delay = 1s,
                            .block_after = 3, .decay = std::chrono::minutes(10)};
    TestServer ts(config);
    const Headers stale{{"X-Api-Key", std::string(64, 'f')}};
    for (int poll = 0; poll < 20; ++poll) {
        EXPECT_EQ(http_request(ts.port(), "GET", "/api/echo/1", stale).status, 401);
    }
    EXPECT_EQ(http_request(ts.port(), "GET", "/api/echo/1", kAuth).status, 200);
}

TEST(Origin, ForeignOriginRefusedOnStateChangingRequests) {
    ServerConfig config = test_config();
    config.allowed_origins = {"http://arm.local"};
    TestServer ts(config);
    const std::string own = "http://127.0.0.1:" + std::to_string(ts.port());
    auto with_origin = [&](const std::string& method, const std::string& origin) {
        return http_request(ts.port(), method, method == "GET" ? "/api/echo/1" : "/api/echo",
                            {{"X-Api-Key", kToken}, {"Origin", origin}}, method == "GET" ? "" : "{}");
    };
    auto foreign = with_origin("POST", "http://evil.example");
    EXPECT_EQ(foreign.status, 403);
    EXPECT_EQ(foreign.error_code(), "forbidden_origin");
    EXPECT_EQ(with_origin("POST", own).status, 200);
    EXPECT_EQ(with_origin("POST", "http://arm.local").status, 200);
    EXPECT_EQ(with_origin("GET", "http://evil.example").status, 200);  // reads are not state changes
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/echo", kAuth, "{}").status, 200);  // no Origin

    WsClient ws_foreign;
    EXPECT_EQ(ws_foreign.connect(ts.port(), "http://evil.example"), 403);
    WsClient ws_own;
    EXPECT_EQ(ws_own.connect(ts.port(), own), 101);
}

TEST(HostPolicy, NamesTheServerAnswersTo) {
    const std::vector<std::string> names{"arm-cell-3", "Arm.Example.Org"};
    struct Case {
        std::optional<std::string_view> host;
        bool allowed;
    };
    const std::vector<Case> cases{
        {std::nullopt, true},          {"", true},
        {"127.0.0.1:8080", true},      {"10.1.2.3", true},
        {"[::1]:8080", true},          {"[fe80::1]", true},
        {"localhost", true},           {"LOCALHOST:8080", true},
        {"localhost.", true},          {"cell.localhost:80", true},
        {"arm-cell-3:8080", true},     {"arm.example.org", true},
        {"evil.example", false},       {"evil.example:8080", false},
        {"arm-cell-3.evil.example", false}, {"localhost.evil.example", false},
        {"127.0.0.1.evil.example", false},  {"[not-an-address]:80", false},
        {"[::1", false},               {"arm-cell-3:80x", false},
    };
    for (const auto& c : cases) {
        EXPECT_EQ(host_allowed(c.host, names), c.allowed) << (c.host ? std::string(*c.host) : "(none)");
    }
}

// DNS rebinding: a page on evil.example whose name now resolves to 127.0.0.1 reaches the server
// with Host: evil.example, on every kind of request, the public reads and the page included.
TEST(HostPolicy, AnUnknownHostIsRefusedBeforeRouting) {
    ServerConfig config = test_config();
    config.public_reads = true;
    config.allowed_hosts = {"arm.local"};
    TestServer ts(config);
    const Headers evil{{"Host", "evil.example"}};
    for (const auto& [method, target] : std::vector<std::pair<std::string, std::string>>{
             {"GET", "/api/echo/1"}, {"GET", "/"}, {"GET", "/api/nowhere"}, {"POST", "/api/estop"}}) {
        auto reply = http_request(ts.port(), method, target, evil);
        EXPECT_EQ(reply.status, 421) << method << " " << target;
        EXPECT_EQ(reply.error_code(), "unknown_host") << method << " " << target;
    }
    EXPECT_EQ(http_request(ts.port(), "GET", "/api/echo/1").status, 200);
    EXPECT_EQ(http_request(ts.port(), "GET", "/api/echo/1", {{"Host", "arm.local:8080"}}).status, 200);
    EXPECT_EQ(http_request(ts.port(), "GET", "/api/echo/1", {{"Host", "localhost"}}).status, 200);

    WsClient ws_evil;
    EXPECT_EQ(ws_evil.connect(ts.port(), std::nullopt, "evil.example"), 421);
    WsClient ws_named;
    EXPECT_EQ(ws_named.connect(ts.port(), std::nullopt, "arm.local"), 101);
}

std::string take_lease(std::uint16_t port, const std::string& holder) {
    auto reply = http_request(port, "POST", "/api/lease", kAuth,
                              nlohmann::json{{"holder", holder}}.dump());
    return reply.status == 200 ? reply.json()["lease_id"].get<std::string>() : std::string{};
}

Headers with_lease(const std::string& id) { return {{"X-Api-Key", kToken}, {"X-Lease-Id", id}}; }

bool lease_free_within(std::uint16_t port, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        if (http_request(port, "GET", "/api/lease", kAuth).json()["held"] == false) return true;
    }
    return false;
}

TEST(Lease, TwoClientsContend) {
    TestServer ts;  // lease timeout 400 ms
    auto none = http_request(ts.port(), "POST", "/api/move", kAuth);
    EXPECT_EQ(none.status, 403);
    EXPECT_EQ(none.error_code(), "lease_required");

    const std::string a = take_lease(ts.port(), "alice");
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/move", with_lease(a)).status, 200);

    auto b_take = http_request(ts.port(), "POST", "/api/lease", kAuth, R"({"holder":"bob"})");
    EXPECT_EQ(b_take.status, 409);
    EXPECT_EQ(b_take.error_code(), "lease_held");
    EXPECT_EQ(b_take.json()["error"]["holder"], "alice (127.0.0.1)");
    auto b_move = http_request(ts.port(), "POST", "/api/move", with_lease("not-the-lease"));
    EXPECT_EQ(b_move.status, 409);
    EXPECT_TRUE(b_move.json()["error"]["expires_in_ms"].is_number());
    // Emergency stop works for any authenticated client, lease or not; not without a token.
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/estop", kAuth).status, 200);
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/estop").status, 401);

    auto state = http_request(ts.port(), "GET", "/api/lease", kAuth).json();
    EXPECT_EQ(state["held"], true);
    EXPECT_FALSE(state.contains("lease_id"));

    EXPECT_EQ(http_request(ts.port(), "DELETE", "/api/lease", with_lease("not-the-lease")).status, 409);
    EXPECT_EQ(http_request(ts.port(), "DELETE", "/api/lease", with_lease(a)).status, 204);
    const std::string b = take_lease(ts.port(), "bob");
    ASSERT_FALSE(b.empty());
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/move", with_lease(a)).status, 409);
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/move", with_lease(b)).status, 200);
}

TEST(Lease, EndsAfterInactivityAndActivityRenewsIt) {
    TestServer ts;  // lease timeout 400 ms
    const std::string a = take_lease(ts.port(), "alice");
    ASSERT_FALSE(a.empty());
    // Any request carrying the id renews it: keep it alive past several timeouts.
    const auto until = std::chrono::steady_clock::now() + 1200ms;
    while (std::chrono::steady_clock::now() < until) {
        ASSERT_EQ(http_request(ts.port(), "GET", "/api/echo/1", with_lease(a)).status, 200);
        ASSERT_EQ(http_request(ts.port(), "GET", "/api/lease", kAuth).json()["held"], true);
    }
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/move", with_lease(a)).status, 200);
    EXPECT_TRUE(lease_free_within(ts.port(), 10s));
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/move", with_lease(a)).error_code(), "lease_required");
    EXPECT_FALSE(take_lease(ts.port(), "bob").empty());
}

TEST(Lease, BoundToAWebSocketEndsWithIt) {
    ServerConfig config = test_config();
    config.lease_timeout = std::chrono::minutes(1);
    TestServer ts(config);
    auto ws = std::make_unique<WsClient>();
    const auto session = ws->authenticate(ts.port(), kToken)["session"].get<std::uint64_t>();
    ws->send({{"type", "subscribe"}, {"topics", {"lease"}}});
    ASSERT_TRUE(ws->read_type("subscribed"));
    auto taken = http_request(ts.port(), "POST", "/api/lease", kAuth,
                              nlohmann::json{{"ws_session", session}}.dump());
    ASSERT_EQ(taken.status, 200);
    auto pushed = ws->read_type("lease");
    ASSERT_TRUE(pushed);
    EXPECT_EQ((*pushed)["data"]["held"], true);
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/lease", kAuth,
                           nlohmann::json{{"ws_session", 999}}.dump()).status, 422);
    ws.reset();
    EXPECT_TRUE(lease_free_within(ts.port(), 10s));
}

}  // namespace
}  // namespace armd::api::test
