// Who gets a connection slot, over real sockets from several loopback addresses: the cap per
// address on unauthenticated connections, the header and idle timeouts, displacement at the
// global limit, and the lease holder's connections that nothing displaces.
#include <gtest/gtest.h>

#include <memory>
#include <regex>
#include <thread>
#include <vector>

#include "test_client.hpp"
#include "test_server.hpp"

namespace armd::api::test {
namespace {

const std::string kKeyHeader = std::string("X-Api-Key: ") + kToken + "\r\n";

// One request on a kept-alive connection.
HttpReply ask(RawConnection& conn, const std::string& target, const std::string& headers = "") {
    conn.send("GET " + target + " HTTP/1.1\r\nHost: localhost\r\n" + headers + "\r\n");
    return conn.read_reply();
}

HttpReply post(RawConnection& conn, const std::string& target, const std::string& headers,
               const std::string& body) {
    conn.send("POST " + target + " HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\n" + headers +
              "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body);
    return conn.read_reply();
}

// An anonymous request: /api/throw is open and answers 500, which proves the connection served.
bool served_anonymously(RawConnection& conn) { return ask(conn, "/api/throw").status == 500; }

double closed_count(TestServer& ts, const std::string& reason) {
    const std::string text = ts.on_io([&] { return ts.server().metrics().exposition(); });
    std::smatch match;
    const std::regex line("armd_connections_closed_total\\{reason=\"" + reason + "\"\\} ([0-9.]+)");
    return std::regex_search(text, match, line) ? std::stod(match[1]) : -1;
}

// Long timeouts so that only the limits under test close anything; every anonymous connection
// counts against its address from its accept on.
ServerConfig patient_config() {
    ServerConfig config = test_config();
    config.limits.header_timeout = 30s;
    config.limits.idle_timeout = 30s;
    config.limits.anonymous_grace = std::chrono::milliseconds(0);
    return config;
}

TEST(Admission, PerPeerCapClosesThatAddressesOldestAndLetsOthersIn) {
    ServerConfig config = patient_config();
    config.limits.max_anonymous_per_peer = 3;
    TestServer ts(config);
    std::vector<std::unique_ptr<RawConnection>> flood;
    for (int i = 0; i < 3; ++i) {
        flood.push_back(std::make_unique<RawConnection>(ts.port(), "127.0.0.2"));
        ASSERT_TRUE(served_anonymously(*flood.back()));
    }
    RawConnection fourth(ts.port(), "127.0.0.2");
    EXPECT_TRUE(served_anonymously(fourth));
    EXPECT_TRUE(flood[0]->closed_within(5s));
    EXPECT_TRUE(served_anonymously(*flood[1]));
    EXPECT_TRUE(served_anonymously(*flood[2]));
    RawConnection other(ts.port(), "127.0.0.3");
    EXPECT_TRUE(served_anonymously(other));
    EXPECT_EQ(closed_count(ts, "displaced_peer"), 1);
}

TEST(Admission, AuthenticatedConnectionsDoNotCountAgainstTheirAddress) {
    ServerConfig config = patient_config();
    config.limits.max_anonymous_per_peer = 2;
    TestServer ts(config);
    std::vector<std::unique_ptr<RawConnection>> held;
    for (int i = 0; i < 4; ++i) {
        held.push_back(std::make_unique<RawConnection>(ts.port(), "127.0.0.4"));
        ASSERT_EQ(ask(*held.back(), "/api/echo/1", kKeyHeader).status, 200);
    }
    for (int i = 0; i < 2; ++i) {
        held.push_back(std::make_unique<RawConnection>(ts.port(), "127.0.0.4"));
        ASSERT_TRUE(served_anonymously(*held.back()));
    }
    for (auto& conn : held) EXPECT_EQ(ask(*conn, "/api/echo/1", kKeyHeader).status, 200);
    EXPECT_EQ(closed_count(ts, "displaced_peer"), 0);
}

TEST(Admission, ManyConnectingAtOnceFromOneAddressAreAllLetIn) {
    ServerConfig config = test_config();
    config.limits.max_anonymous_per_peer = 2;
    config.limits.anonymous_grace = std::chrono::minutes(1);
    config.limits.header_timeout = 30s;
    TestServer ts(config);
    std::vector<std::unique_ptr<RawConnection>> storm;
    for (int i = 0; i < 6; ++i) storm.push_back(std::make_unique<RawConnection>(ts.port(), "127.0.0.2"));
    for (auto& conn : storm) EXPECT_EQ(ask(*conn, "/api/echo/1", kKeyHeader).status, 200);
    EXPECT_EQ(closed_count(ts, "displaced_peer"), 0);
}

TEST(Admission, SlowHeadersAreClosedAtTheHeaderTimeout) {
    ServerConfig config = test_config();  // header timeout 300 ms
    config.limits.idle_timeout = std::chrono::minutes(1);
    config.limits.body_timeout = std::chrono::minutes(1);
    TestServer ts(config);
    // Silent from the start: the header timeout runs from the accept, not the idle timeout.
    RawConnection silent(ts.port(), "127.0.0.2");
    RawConnection loris(ts.port(), "127.0.0.3");
    loris.send("GET /api/echo/1 HTTP/1.1\r\nHost: localhost\r\n");
    RawConnection kept(ts.port(), "127.0.0.4");
    ASSERT_EQ(ask(kept, "/api/echo/1", kKeyHeader).status, 200);
    kept.send("GET /api/echo/2 HTTP/1.1\r\n");  // a later request's first byte starts its clock
    EXPECT_TRUE(silent.closed_within(30s));
    EXPECT_TRUE(loris.closed_within(30s));
    EXPECT_TRUE(kept.closed_within(30s));
    EXPECT_EQ(closed_count(ts, "header_timeout"), 3);
}

TEST(Admission, AtTheGlobalLimitTheOldestAnonymousThenTheOldestIdleMakesRoom) {
    ServerConfig config = patient_config();
    config.limits.max_connections = 3;
    TestServer ts(config);
    RawConnection authed(ts.port(), "127.0.0.2");
    ASSERT_EQ(ask(authed, "/api/echo/1", kKeyHeader).status, 200);
    RawConnection older(ts.port(), "127.0.0.3");
    ASSERT_TRUE(served_anonymously(older));
    RawConnection younger(ts.port(), "127.0.0.4");
    ASSERT_TRUE(served_anonymously(younger));

    RawConnection first(ts.port(), "127.0.0.5");
    EXPECT_EQ(ask(first, "/api/echo/1", kKeyHeader).status, 200);
    EXPECT_TRUE(older.closed_within(5s));
    RawConnection second(ts.port(), "127.0.0.6");
    EXPECT_EQ(ask(second, "/api/echo/1", kKeyHeader).status, 200);
    EXPECT_TRUE(younger.closed_within(5s));
    // Only authenticated idle connections left: the one idle longest since its accept goes.
    RawConnection third(ts.port(), "127.0.0.7");
    EXPECT_EQ(ask(third, "/api/echo/1", kKeyHeader).status, 200);
    EXPECT_TRUE(authed.closed_within(5s));
    EXPECT_EQ(ask(first, "/api/echo/1", kKeyHeader).status, 200);
    EXPECT_EQ(ask(second, "/api/echo/1", kKeyHeader).status, 200);
    EXPECT_EQ(closed_count(ts, "displaced_global"), 3);
}

TEST(Admission, TheLeaseHoldersConnectionAndWebSocketAreNeverDisplaced) {
    ServerConfig config = patient_config();
    config.limits.max_connections = 3;
    config.lease_timeout = std::chrono::minutes(1);
    TestServer ts(config, [](Server& server) { server.hub().add_topic("job", TopicKind::event); });
    WsClient ws;
    const auto session = ws.authenticate(ts.port(), kToken)["session"].get<std::uint64_t>();
    ws.send({{"type", "subscribe"}, {"topics", {"job"}}});
    ASSERT_TRUE(ws.read_type("subscribed"));
    RawConnection holder(ts.port());
    const auto taken = post(holder, "/api/lease", kKeyHeader, nlohmann::json{{"ws_session", session}}.dump());
    ASSERT_EQ(taken.status, 200);
    const std::string lease_header = kKeyHeader + "X-Lease-Id: " + taken.json()["lease_id"].get<std::string>() + "\r\n";
    ASSERT_EQ(ask(holder, "/api/echo/1", lease_header).status, 200);

    // The third slot: an anonymous connection gives way to a newcomer, the holder's do not.
    RawConnection anonymous(ts.port(), "127.0.0.2");
    ASSERT_TRUE(served_anonymously(anonymous));
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/estop", {{"X-Api-Key", kToken}}, "", "127.0.0.3").status, 200);
    EXPECT_TRUE(anonymous.closed_within(5s));

    // Every slot held by what never gives way: a newcomer is closed unanswered.
    WsClient viewer;
    viewer.authenticate(ts.port(), kToken);
    EXPECT_EQ(http_request(ts.port(), "POST", "/api/estop", {{"X-Api-Key", kToken}}, "", "127.0.0.3").status, 0);
    EXPECT_EQ(closed_count(ts, "refused_full"), 1);
    EXPECT_EQ(post(holder, "/api/move", lease_header, "{}").status, 200);
    ts.on_io([&] { (void)ts.server().hub().publish("job", {{"n", 1}}); });
    EXPECT_TRUE(ws.read_type("job"));
}

TEST(Admission, AnUnauthenticatedWebSocketCountsAgainstItsAddress) {
    ServerConfig config = patient_config();
    config.limits.max_anonymous_per_peer = 1;
    config.limits.ws_auth_timeout = 30s;
    TestServer ts(config);
    WsClient pending;
    ASSERT_EQ(pending.connect(ts.port()), 101);
    RawConnection newcomer(ts.port());
    EXPECT_TRUE(served_anonymously(newcomer));
    EXPECT_FALSE(pending.read(5s));
    EXPECT_EQ(closed_count(ts, "displaced_peer"), 1);
}

// The WebSocket handshake and an auth frame by hand, so nothing ever answers the server's pings.
void raw_websocket_auth(RawConnection& conn, std::uint16_t port) {
    conn.send("GET /ws HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
              "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
              "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n");
    ASSERT_EQ(conn.read_reply().status, 101);
    const std::string auth = nlohmann::json{{"type", "auth"}, {"token", kToken}}.dump();
    ASSERT_LT(auth.size(), 126u);
    // FIN + text, masked with a zero key (RFC 6455: clients must mask; any key will do).
    std::string frame{'\x81', static_cast<char>(0x80 | auth.size()), '\0', '\0', '\0', '\0'};
    conn.send(frame + auth);
}

TEST(WebSocket, PingTimeoutDropsADeadPeerAndKeepsALiveOne) {
    ServerConfig config = test_config();
    config.limits.ws_idle_timeout = std::chrono::milliseconds(400);
    TestServer ts(config, [](Server& server) { server.hub().add_topic("job", TopicKind::event); });
    WsClient live;
    live.authenticate(ts.port(), kToken);
    live.send({{"type", "subscribe"}, {"topics", {"job"}}});
    ASSERT_TRUE(live.read_type("subscribed"));
    RawConnection dead(ts.port());
    raw_websocket_auth(dead, ts.port());
    // Reading answers the server's pings, so the live client outlasts the dead one.
    std::optional<nlohmann::json> pushed;
    std::thread reader([&] { pushed = live.read_type("job", 30s); });
    EXPECT_TRUE(dead.closed_within(30s));
    ts.on_io([&] { (void)ts.server().hub().publish("job", {{"n", 1}}); });
    reader.join();
    EXPECT_TRUE(pushed);
    EXPECT_EQ(closed_count(ts, "ws_idle_timeout"), 1);
}

}  // namespace
}  // namespace armd::api::test
