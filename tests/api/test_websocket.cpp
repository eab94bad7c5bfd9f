// The WebSocket over real sockets: auth, subscribe, throttle, slow clients, app handlers.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "test_client.hpp"
#include "test_server.hpp"

namespace armd::api::test {
namespace {

constexpr int kPolicyViolation = 1008;
constexpr int kTryAgainLater = 1013;

void add_topics(Server& server) {
    server.hub().add_topic("ir", TopicKind::sample);
    server.hub().add_topic("job", TopicKind::event);
    server.on_ws_message("ping", [](WsContext& ws, const nlohmann::json& message) {
        ws.reply({{"type", "pong"}, {"echo", message.value("n", 0)}, {"session", ws.session_id}});
    });
}

TEST(WebSocket, AuthenticatesInTheFirstMessage) {
    TestServer ts(test_config(), add_topics);
    WsClient good;
    const auto ok = good.authenticate(ts.port(), kToken);
    EXPECT_EQ(ok["access"], "token");
    EXPECT_TRUE(ok["session"].is_number_unsigned());

    WsClient wrong;
    ASSERT_EQ(wrong.connect(ts.port()), 101);
    wrong.send({{"type", "auth"}, {"token", std::string(64, 'f')}});
    EXPECT_FALSE(wrong.read());
    EXPECT_EQ(wrong.close_code(), kPolicyViolation);

    WsClient skipped;
    ASSERT_EQ(skipped.connect(ts.port()), 101);
    skipped.send({{"type", "subscribe"}, {"topics", {"ir"}}});
    EXPECT_FALSE(skipped.read());
    EXPECT_EQ(skipped.close_code(), kPolicyViolation);

    WsClient silent;  // auth timeout is 300 ms in the test config
    ASSERT_EQ(silent.connect(ts.port()), 101);
    EXPECT_FALSE(silent.read(10s));
    EXPECT_EQ(silent.close_code(), kPolicyViolation);
}

TEST(WebSocket, SubscribeAndReceiveTopics) {
    TestServer ts(test_config(), add_topics);
    WsClient ws;
    ws.authenticate(ts.port(), kToken);
    ws.send({{"type", "subscribe"}, {"topics", {"job", "nope"}}});
    auto subscribed = ws.read_type("subscribed");
    ASSERT_TRUE(subscribed);
    EXPECT_EQ((*subscribed)["topics"], nlohmann::json({"job"}));
    EXPECT_EQ((*subscribed)["unknown"], nlohmann::json({"nope"}));
    ts.on_io([&] {
        (void)ts.server().hub().publish("ir", {{"mm", 1}});  // not subscribed
        (void)ts.server().hub().publish("job", {{"state", "running"}});
    });
    auto pushed = ws.read();
    ASSERT_TRUE(pushed);
    EXPECT_EQ((*pushed)["topic"], "job");
    EXPECT_EQ((*pushed)["data"]["state"], "running");
    EXPECT_EQ((*pushed)["seq"], 1);
    EXPECT_TRUE((*pushed)["t"].is_number());
}

TEST(WebSocket, AppHandlersAndErrors) {
    TestServer ts(test_config(), add_topics);
    WsClient ws;
    const auto session = ws.authenticate(ts.port(), kToken)["session"];
    ws.send({{"type", "ping"}, {"n", 7}});
    auto pong = ws.read_type("pong");
    ASSERT_TRUE(pong);
    EXPECT_EQ((*pong)["echo"], 7);
    EXPECT_EQ((*pong)["session"], session);
    ws.send({{"type", "teleport"}});
    EXPECT_EQ(ws.read_type("error").value()["code"], "unknown_type");
    ws.send_text("{broken");
    EXPECT_EQ(ws.read_type("error").value()["code"], "invalid_json");
    ws.send({{"type", "subscribe"}, {"topics", "ir"}});
    EXPECT_EQ(ws.read_type("error").value()["code"], "bad_request");
}

TEST(WebSocket, ReadOnlySessionWhenReadsArePublic) {
    ServerConfig config = test_config();
    config.public_reads = true;
    TestServer ts(config, add_topics);
    WsClient ws;
    ASSERT_EQ(ws.connect(ts.port()), 101);
    ws.send({{"type", "auth"}});
    EXPECT_EQ(ws.read_type("auth_ok").value()["access"], "read");
    ws.send({{"type", "ping"}});
    EXPECT_EQ(ws.read_type("error").value()["code"], "unauthorized");
}

TEST(WebSocket, OversizedMessageClosesTheSocket) {
    TestServer ts(test_config(), add_topics);
    WsClient ws;
    ws.authenticate(ts.port(), kToken);
    ws.send({{"type", "ping"}, {"pad", std::string(32 * 1024, 'x')}});
    EXPECT_FALSE(ws.read_type("pong"));
    EXPECT_TRUE(ws.closed());
}

TEST(WebSocket, ThrottlesSamplesToTheRequestedRate) {
    TestServer ts(test_config(), add_topics);
    WsClient ws;
    ws.authenticate(ts.port(), kToken);
    ws.send({{"type", "subscribe"}, {"topics", {"ir"}}, {"max_rate_hz", 10}});
    ASSERT_TRUE(ws.read_type("subscribed"));
    constexpr int kSamples = 40;
    std::thread producer([&] {
        for (int i = 1; i <= kSamples; ++i) {
            ts.on_io([&] { (void)ts.server().hub().publish("ir", {{"i", i}}); });
            std::this_thread::sleep_for(10ms);  // paces the producer; nothing waits on it
        }
    });
    std::vector<std::chrono::steady_clock::time_point> arrivals;
    int last = 0;
    while (last < kSamples) {
        auto message = ws.read(10s);
        ASSERT_TRUE(message);
        last = (*message)["data"]["i"];
        arrivals.push_back(std::chrono::steady_clock::now());
    }
    producer.join();
    const auto n = static_cast<int>(arrivals.size());
    EXPECT_LT(n, kSamples);
    // 10 Hz: the server spaces deliveries at least 100 ms apart; one interval of slack covers
    // our own scheduling delay on the first and last arrival.
    EXPECT_GE(arrivals.back() - arrivals.front(), (n - 2) * 100ms);
}

std::string big_payload() { return std::string(64 * 1024, 'p'); }

TEST(WebSocket, ASlowSampleClientLosesSamplesAndDelaysNoOne) {
    TestServer ts(test_config(), add_topics);
    WsClient stalled;
    WsClient fast;
    for (WsClient* ws : {&stalled, &fast}) {
        ws->authenticate(ts.port(), kToken);
        ws->send({{"type", "subscribe"}, {"topics", {"ir"}}});
        ASSERT_TRUE(ws->read_type("subscribed"));
    }
    constexpr int kSamples = 300;  // ~19 MB: far beyond what socket buffers absorb
    std::atomic<int> fast_last = 0;
    std::thread reader([&] {
        while (fast_last < kSamples) {
            auto message = fast.read(20s);
            if (!message) return;
            fast_last = (*message)["data"]["i"];
        }
    });
    for (int i = 1; i <= kSamples; ++i) {
        ts.on_io([&] { (void)ts.server().hub().publish("ir", {{"i", i}, {"pad", big_payload()}}); });
    }
    reader.join();
    EXPECT_EQ(fast_last, kSamples);  // the stalled client held nobody up

    // The stalled client now reads: it skipped samples but ends on the latest.
    int received = 0;
    int last = 0;
    while (last < kSamples) {
        auto message = stalled.read(20s);
        ASSERT_TRUE(message);
        last = (*message)["data"]["i"];
        ++received;
    }
    EXPECT_LT(received, kSamples);
}

TEST(WebSocket, AnEventClientThatFallsBehindIsDropped) {
    ServerConfig config = test_config();
    config.limits.ws_event_queue = 8;
    TestServer ts(config, add_topics);
    WsClient stalled;
    WsClient fast;
    for (WsClient* ws : {&stalled, &fast}) {
        ws->authenticate(ts.port(), kToken);
        ws->send({{"type", "subscribe"}, {"topics", {"job"}}});
        ASSERT_TRUE(ws->read_type("subscribed"));
    }
    constexpr int kEvents = 300;
    std::atomic<int> fast_count = 0;
    std::atomic<bool> in_order = true;
    std::thread reader([&] {
        while (fast_count < kEvents) {
            auto message = fast.read(20s);
            if (!message) return;
            if ((*message)["data"]["i"] != fast_count + 1) in_order = false;
            ++fast_count;
        }
    });
    // Paced by the fast client's progress (an event, not a clock), so only the stalled one lags.
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    for (int i = 1; i <= kEvents; ++i) {
        while (fast_count < i - 4 && std::chrono::steady_clock::now() < deadline) {
            std::this_thread::yield();
        }
        ts.on_io([&] { (void)ts.server().hub().publish("job", {{"i", i}, {"pad", big_payload()}}); });
    }
    reader.join();
    EXPECT_EQ(fast_count, kEvents);  // every event, in order, despite the stalled client
    EXPECT_TRUE(in_order);

    int received = 0;
    while (stalled.read(20s)) ++received;
    EXPECT_LT(received, kEvents);
    EXPECT_TRUE(stalled.closed());
    // The close frame is only seen if it got through before the hard close.
    EXPECT_TRUE(stalled.close_code() == kTryAgainLater || stalled.close_code() == 0);
}

TEST(WebSocket, StopSaysGoingAway) {
    TestServer ts(test_config(), add_topics);
    WsClient ws;
    ws.authenticate(ts.port(), kToken);
    ts.stop();
    EXPECT_FALSE(ws.read(10s));
    EXPECT_EQ(ws.close_code(), 1001);
    EXPECT_TRUE(ts.io_finished_within(10s));
}

}  // namespace
}  // namespace armd::api::test
