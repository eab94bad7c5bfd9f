// The pure pieces of the api layer, without sockets.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "api/api_token.hpp"
#include "api/auth_throttle.hpp"
#include "api/control_lease.hpp"
#include "api/metrics.hpp"
#include "api/origin_policy.hpp"
#include "api/router.hpp"
#include "api/static_files.hpp"
#include "api/ws_hub.hpp"
#include "common/log.hpp"

namespace armd::api {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

Response ok(RequestContext&) { return json_response({{"ok", true}}); }

TEST(Router, MatchesParamsAndPrefersLiterals) {
    Router router;
    router.add("GET", "/api/jobs/{id}", {.summary = "one"}, SyncHandler(ok));
    router.add("GET", "/api/jobs/stats", {.summary = "stats"}, SyncHandler(ok));
    router.add("DELETE", "/api/jobs/{id}", {.summary = "delete"}, SyncHandler(ok));

    auto one = router.match("GET", "/api/jobs/a%20b");
    ASSERT_NE(one.route, nullptr);
    EXPECT_EQ(one.route->pattern, "/api/jobs/{id}");
    EXPECT_EQ(one.params.at("id"), "a b");
    EXPECT_EQ(router.match("GET", "/api/jobs/stats").route->meta.summary, "stats");
    EXPECT_EQ(router.match("HEAD", "/api/jobs/7").route->method, "GET");

    auto wrong_method = router.match("PUT", "/api/jobs/7");
    EXPECT_EQ(wrong_method.route, nullptr);
    EXPECT_EQ(wrong_method.allowed, (std::vector<std::string>{"GET", "HEAD", "DELETE"}));
    auto missing = router.match("GET", "/api/jobs/7/extra");
    EXPECT_EQ(missing.route, nullptr);
    EXPECT_TRUE(missing.allowed.empty());
    EXPECT_EQ(router.match("GET", "/api/jobs/").route, nullptr);
}

TEST(Router, RefusesDuplicatesAndBadPatterns) {
    Router router;
    router.add("GET", "/a/{x}", {}, SyncHandler(ok));
    EXPECT_THROW(router.add("GET", "/a/{x}", {}, SyncHandler(ok)), std::invalid_argument);
    EXPECT_THROW(router.add("GET", "/b/x{y}", {}, SyncHandler(ok)), std::invalid_argument);
    EXPECT_THROW(router.add("GET", "no-slash", {}, SyncHandler(ok)), std::invalid_argument);
}

TEST(AuthThrottle, DelaysGrowThenBlockThenDecay) {
    AuthThrottle throttle({.free_failures = 2, .base_delay = 100ms, .max_delay = 350ms,
                           .block_after = 6, .decay = 10s});
    const auto t0 = Clock::now();
    const std::string ip = "10.0.0.1";
    int guesses = 0;
    const auto guess = [&](Clock::time_point at) {
        return throttle.record_failure(ip, "guess-" + std::to_string(++guesses), at);
    };
    EXPECT_EQ(guess(t0), 0ms);
    EXPECT_EQ(guess(t0), 0ms);
    EXPECT_EQ(guess(t0), 100ms);
    EXPECT_EQ(guess(t0), 200ms);
    EXPECT_EQ(guess(t0), 350ms);
    EXPECT_FALSE(throttle.blocked(ip, t0));
    EXPECT_EQ(guess(t0), 350ms);
    EXPECT_TRUE(throttle.blocked(ip, t0));
    EXPECT_FALSE(throttle.blocked("10.0.0.2", t0));
    EXPECT_FALSE(throttle.blocked(ip, t0 + 10s));
    EXPECT_EQ(throttle.failures(ip, t0 + 30s), 3u);
    EXPECT_EQ(throttle.failures(ip, t0 + 10min), 0u);
    guess(t0 + 10min);
    throttle.record_success(ip);
    EXPECT_EQ(throttle.failures(ip, t0 + 10min), 0u);
}

TEST(AuthThrottle, AStaleTokenRepeatedIsOneGuess) {
    AuthThrottle throttle({.free_failures = 1, .base_delay = 100ms, .max_delay = 1s,
                           .block_after = 3, .decay = 10min});
    const auto t0 = Clock::now();
    const std::string ip = "127.0.0.1";
    EXPECT_EQ(throttle.record_failure(ip, "stale", t0), 0ms);
    for (int poll = 0; poll < 50; ++poll) EXPECT_EQ(throttle.record_failure(ip, "stale", t0), 0ms);
    EXPECT_EQ(throttle.failures(ip, t0), 1u);
    EXPECT_FALSE(throttle.blocked(ip, t0));
    // An empty token is a guess like any other, and so is its repeat only once.
    EXPECT_EQ(throttle.record_failure(ip, "", t0), 100ms);
    EXPECT_EQ(throttle.record_failure(ip, "", t0), 0ms);
    EXPECT_EQ(throttle.failures(ip, t0), 2u);
    // Only the last four are remembered: the fifth new guess pushes "stale" out.
    for (const char* token : {"a", "b", "c"}) throttle.record_failure(ip, token, t0);
    EXPECT_TRUE(throttle.blocked(ip, t0));
    EXPECT_EQ(throttle.failures(ip, t0), 5u);
    throttle.record_failure(ip, "stale", t0);
    EXPECT_EQ(throttle.failures(ip, t0), 6u);
    // Tokens too long to remember always count.
    const std::string long_guess(200, 'x');
    throttle.record_failure(ip, long_guess, t0);
    throttle.record_failure(ip, long_guess, t0);
    EXPECT_EQ(throttle.failures(ip, t0), 8u);
}

TEST(ControlLease, OneHolderRenewalAndExpiry) {
    ControlLease lease(1s);
    int changes = 0;
    lease.on_change([&](const auto&) { ++changes; });
    const auto t0 = Clock::now();
    auto a = lease.take("a", std::nullopt, std::nullopt, t0);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a->id.size(), 32u);
    EXPECT_EQ(lease.take("b", std::nullopt, std::nullopt, t0).error().code, "lease_held");
    EXPECT_EQ(lease.check(a->id, t0), ControlLease::Verdict::granted);
    EXPECT_EQ(lease.check("guess", t0), ControlLease::Verdict::held_by_other);
    EXPECT_EQ(lease.check(std::nullopt, t0), ControlLease::Verdict::held_by_other);
    EXPECT_TRUE(lease.renew(a->id, t0 + 900ms));
    EXPECT_EQ(lease.check(a->id, t0 + 1500ms), ControlLease::Verdict::granted);
    EXPECT_EQ(lease.check(a->id, t0 + 1900ms), ControlLease::Verdict::required);
    EXPECT_EQ(changes, 2);
    auto b = lease.take("b", 7, std::nullopt, t0 + 2s);
    ASSERT_TRUE(b.ok());
    EXPECT_FALSE(lease.release(a->id, t0 + 2s));
    EXPECT_TRUE(lease.renew_ws(7, t0 + 2500ms));
    EXPECT_FALSE(lease.renew_ws(8, t0 + 2500ms));
    lease.ws_closed(7, t0 + 2600ms);
    EXPECT_FALSE(lease.current(t0 + 2600ms).has_value());
    auto c = lease.take("c", std::nullopt, std::nullopt, t0 + 3s);
    EXPECT_TRUE(lease.release(c->id, t0 + 3s));
}

TEST(OriginPolicy, OwnOriginAllowListOrNone) {
    const std::vector<std::string> allowed{"http://arm.local:8080"};
    const bool plain = false;
    EXPECT_TRUE(origin_allowed(std::nullopt, "127.0.0.1:8080", plain, allowed));
    EXPECT_TRUE(origin_allowed("http://127.0.0.1:8080", "127.0.0.1:8080", plain, allowed));
    EXPECT_TRUE(origin_allowed("HTTP://Arm.Local:8080", "127.0.0.1:8080", plain, allowed));
    EXPECT_FALSE(origin_allowed("http://evil.example", "127.0.0.1:8080", plain, allowed));
    EXPECT_FALSE(origin_allowed("http://127.0.0.1:8081", "127.0.0.1:8080", plain, allowed));
    EXPECT_FALSE(origin_allowed("null", "127.0.0.1:8080", plain, allowed));
    EXPECT_FALSE(origin_allowed("http://127.0.0.1:8080.evil.example", "127.0.0.1:8080", plain, allowed));
    EXPECT_TRUE(is_state_changing("DELETE"));
    EXPECT_FALSE(is_state_changing("GET"));
}

// Over TLS the page's own origin is https://host; a page served over plain HTTP under the same
// name is another origin (it could be anyone's on the path), so it is refused.
TEST(OriginPolicy, OverTlsTheOwnOriginIsHttps) {
    const std::vector<std::string> none;
    EXPECT_TRUE(origin_allowed("https://127.0.0.1:8443", "127.0.0.1:8443", true, none));
    EXPECT_FALSE(origin_allowed("http://127.0.0.1:8443", "127.0.0.1:8443", true, none));
    EXPECT_FALSE(origin_allowed("https://127.0.0.1:8443", "127.0.0.1:8443", false, none));
}

class TokenFile : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("armd_token_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(TokenFile, CreatedOnceWithMode0600) {
    int shown = 0;
    std::string shown_token;
    auto show = [&](std::string_view token) {
        ++shown;
        shown_token = token;
    };
    auto first = load_or_create_token(dir_ / "token", show);
    ASSERT_TRUE(first.ok()) << first.error().message;
    EXPECT_EQ(first.value().size(), 64u);
    EXPECT_EQ(shown_token, first.value());
    struct stat info {};
    ASSERT_EQ(::stat((dir_ / "token").c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0600u);
    auto second = load_or_create_token(dir_ / "token", show);
    EXPECT_EQ(second.value(), first.value());
    EXPECT_EQ(shown, 1);
    EXPECT_NE(generate_token().value(), first.value());
}

TEST_F(TokenFile, RefusesWorldReadableFile) {
    std::ofstream(dir_ / "token") << std::string(64, 'a') << "\n";
    ::chmod((dir_ / "token").c_str(), 0644);
    auto loaded = load_or_create_token(dir_ / "token", [](std::string_view) {});
    ASSERT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.error().code, "bad_token_file");
    EXPECT_NE(loaded.error().message.find("0644"), std::string::npos);
}

TEST(Token, ComparesAndExtracts) {
    EXPECT_TRUE(token_equals("abc123", "abc123"));
    EXPECT_FALSE(token_equals("abc124", "abc123"));
    EXPECT_FALSE(token_equals("abc12", "abc123"));
    EXPECT_FALSE(token_equals("abc1234", "abc123"));
    EXPECT_FALSE(token_equals("", ""));
    EXPECT_EQ(presented_token("k", std::nullopt), "k");
    EXPECT_EQ(presented_token(std::nullopt, "Bearer t0k"), "t0k");
    EXPECT_EQ(presented_token(std::nullopt, "bearer t0k"), "t0k");
    EXPECT_FALSE(presented_token(std::nullopt, "Basic dXNlcg==").has_value());
    EXPECT_FALSE(presented_token(std::nullopt, std::nullopt).has_value());
}

Frame frame(const std::string& text) { return std::make_shared<const std::string>(text); }

std::string text_of(const Outbox::Next& next) {
    const auto* f = std::get_if<Frame>(&next);
    return f ? **f : std::string{};
}

TEST(Outbox, SamplesKeepLatestEventsQueueInOrder) {
    int wakes = 0;
    Outbox outbox(8, [&] { ++wakes; }, [] {});
    outbox.subscribe("ir", TopicKind::sample, 0);
    outbox.subscribe("job", TopicKind::event, 0);
    outbox.offer("ir", TopicKind::sample, frame("ir1"));
    outbox.offer("ir", TopicKind::sample, frame("ir2"));
    outbox.offer("job", TopicKind::event, frame("job1"));
    outbox.offer("job", TopicKind::event, frame("job2"));
    outbox.offer("other", TopicKind::event, frame("ignored"));
    EXPECT_EQ(wakes, 1);
    const auto now = Clock::now();
    EXPECT_EQ(text_of(outbox.next(now)), "job1");
    EXPECT_EQ(text_of(outbox.next(now)), "job2");
    EXPECT_EQ(text_of(outbox.next(now)), "ir2");
    EXPECT_TRUE(std::holds_alternative<Outbox::Idle>(outbox.next(now)));
    EXPECT_EQ(outbox.dropped_samples(), 1u);
}

TEST(Outbox, ThrottlesSamplesButNotEvents) {
    Outbox outbox(8, [] {}, [] {});
    outbox.subscribe("ir", TopicKind::sample, 10);
    outbox.subscribe("job", TopicKind::event, 10);
    const auto t0 = Clock::now();
    outbox.offer("ir", TopicKind::sample, frame("ir1"));
    EXPECT_EQ(text_of(outbox.next(t0)), "ir1");
    outbox.offer("ir", TopicKind::sample, frame("ir2"));
    outbox.offer("job", TopicKind::event, frame("job1"));
    EXPECT_EQ(text_of(outbox.next(t0 + 10ms)), "job1");
    const auto wait = outbox.next(t0 + 10ms);
    ASSERT_TRUE(std::holds_alternative<Clock::time_point>(wait));
    EXPECT_EQ(std::get<Clock::time_point>(wait), t0 + 100ms);
    EXPECT_EQ(text_of(outbox.next(t0 + 100ms)), "ir2");
}

TEST(Outbox, EventOverflowReportsOnce) {
    int overflows = 0;
    Outbox outbox(2, [] {}, [&] { ++overflows; });
    outbox.subscribe("job", TopicKind::event, 0);
    for (int i = 0; i < 5; ++i) outbox.offer("job", TopicKind::event, frame("e"));
    EXPECT_EQ(overflows, 1);
    EXPECT_TRUE(outbox.overflowed());
}

TEST(Hub, PublishesSequencedEnvelopes) {
    Hub hub;
    hub.add_topic("ir", TopicKind::sample);
    auto outbox = std::make_shared<Outbox>(8, [] {}, [] {});
    outbox->subscribe("ir", TopicKind::sample, 0);
    hub.attach(outbox);
    ASSERT_TRUE(hub.publish("ir", {{"mm", 1}}).ok());
    ASSERT_TRUE(hub.publish("ir", {{"mm", 2}}).ok());
    EXPECT_EQ(hub.publish("nope", {}).error().code, "unknown_topic");
    const auto message = nlohmann::json::parse(text_of(outbox->next(Clock::now())));
    EXPECT_EQ(message["topic"], "ir");
    EXPECT_EQ(message["seq"], 2);
    EXPECT_EQ(message["data"]["mm"], 2);
    EXPECT_GT(message["t"].get<double>(), 1.6e9);
    EXPECT_EQ(hub.client_count(), 1u);
    outbox.reset();
    EXPECT_EQ(hub.client_count(), 0u);
}

TEST(Metrics, PrometheusTextFormat) {
    Metrics metrics;
    metrics.counter("armd_requests_total", "Requests", {{"route", "/a"}, {"status", "200"}}).inc();
    metrics.counter("armd_requests_total", "Requests", {{"route", "/a"}, {"status", "200"}}).inc(2);
    metrics.gauge("armd_link_up", "Link state").set(1);
    metrics.gauge("armd_odd", "Odd \"label\"", {{"v", "a\"b\\c\nd"}}).set(0.5);
    const std::string text = metrics.exposition();
    EXPECT_NE(text.find("# TYPE armd_requests_total counter\n"), std::string::npos);
    EXPECT_NE(text.find("armd_requests_total{route=\"/a\",status=\"200\"} 3\n"), std::string::npos);
    EXPECT_NE(text.find("# TYPE armd_link_up gauge\narmd_link_up 1\n"), std::string::npos);
    EXPECT_NE(text.find("armd_odd{v=\"a\\\"b\\\\c\\nd\"} 0.5\n"), std::string::npos);
    EXPECT_THROW(metrics.gauge("armd_requests_total", "x"), std::invalid_argument);
    EXPECT_THROW(metrics.counter("2bad", "x"), std::invalid_argument);
}

TEST(Metrics, HistogramIsExposedCumulativeWithSumAndCount) {
    Metrics metrics;
    auto& h = metrics.histogram("armd_wait_seconds", "Waits", {0.1, 0.5, 2}, {{"route", "/a"}});
    for (double seconds : {0.0625, 0.25, 0.375, 7.0}) h.observe(seconds);
    metrics.histogram("armd_wait_seconds", "Waits", {0.1, 0.5, 2}, {{"route", "/b"}});
    EXPECT_EQ(metrics.exposition(),
              "# HELP armd_wait_seconds Waits\n"
              "# TYPE armd_wait_seconds histogram\n"
              "armd_wait_seconds_bucket{route=\"/a\",le=\"0.1\"} 1\n"
              "armd_wait_seconds_bucket{route=\"/a\",le=\"0.5\"} 3\n"
              "armd_wait_seconds_bucket{route=\"/a\",le=\"2\"} 3\n"
              "armd_wait_seconds_bucket{route=\"/a\",le=\"+Inf\"} 4\n"
              "armd_wait_seconds_sum{route=\"/a\"} 7.6875\n"
              "armd_wait_seconds_count{route=\"/a\"} 4\n"
              "armd_wait_seconds_bucket{route=\"/b\",le=\"0.1\"} 0\n"
              "armd_wait_seconds_bucket{route=\"/b\",le=\"0.5\"} 0\n"
              "armd_wait_seconds_bucket{route=\"/b\",le=\"2\"} 0\n"
              "armd_wait_seconds_bucket{route=\"/b\",le=\"+Inf\"} 0\n"
              "armd_wait_seconds_sum{route=\"/b\"} 0\n"
              "armd_wait_seconds_count{route=\"/b\"} 0\n");
}

// As Prometheus's Go client writes them, so PromQL's le="0.0005" matches here as elsewhere.
TEST(Metrics, UnlabelledHistogramGetsLeAloneInGoStyle) {
    Metrics metrics;
    metrics.histogram("armd_cycle_seconds", "Cycles", {0.0005, 1.5, 1e6}).observe(1.5);
    const std::string text = metrics.exposition();
    EXPECT_NE(text.find("armd_cycle_seconds_bucket{le=\"0.0005\"} 0\narmd_cycle_seconds_bucket{le=\"1.5\"} 1\n"
                        "armd_cycle_seconds_bucket{le=\"1e+06\"} 1\narmd_cycle_seconds_bucket{le=\"+Inf\"} 1\n"
                        "armd_cycle_seconds_sum 1.5\narmd_cycle_seconds_count 1\n"),
              std::string::npos)
        << text;
}

TEST(Metrics, HistogramBucketsAreFixedAtRegistration) {
    Metrics metrics;
    metrics.histogram("armd_h_seconds", "H", {1, 2});
    EXPECT_THROW(metrics.histogram("armd_h_seconds", "H", {1, 3}, {{"route", "/a"}}), std::invalid_argument);
    EXPECT_THROW(metrics.histogram("armd_g_seconds", "G", {2, 1}), std::invalid_argument);
    EXPECT_THROW(metrics.histogram("armd_g_seconds", "G", {1, 1}), std::invalid_argument);
    EXPECT_THROW(metrics.histogram("armd_g_seconds", "G", {1, INFINITY}), std::invalid_argument);
    EXPECT_THROW(metrics.histogram("armd_g_seconds", "G", {1}, {{"le", "1"}}), std::invalid_argument);
    EXPECT_THROW(metrics.counter("armd_h_seconds", "H"), std::invalid_argument);
    EXPECT_THROW(metrics.histogram("armd_h_seconds ", "H", {1}), std::invalid_argument);
}

TEST(Metrics, CollectorsRefreshBeforeEachExposition) {
    Metrics metrics;
    auto& depth = metrics.gauge("armd_queue_depth", "Queued");
    int queued = 3;
    metrics.on_collect([&] { depth.set(queued); });
    EXPECT_NE(metrics.exposition().find("armd_queue_depth 3\n"), std::string::npos);
    queued = 5;
    EXPECT_NE(metrics.exposition().find("armd_queue_depth 5\n"), std::string::npos);
}

TEST(StaticHelpers, MimeHashAndEtag) {
    EXPECT_EQ(mime_type("index.HTML"), "text/html; charset=utf-8");
    EXPECT_EQ(mime_type("app.js"), "text/javascript; charset=utf-8");
    EXPECT_EQ(mime_type("font.woff2"), "font/woff2");
    EXPECT_EQ(mime_type("blob.bin"), "application/octet-stream");
    EXPECT_TRUE(is_hashed_asset("app.3f9a2c1b.js"));
    EXPECT_TRUE(is_hashed_asset("index-BkP3x9aZ.js"));
    EXPECT_FALSE(is_hashed_asset("app.js"));
    EXPECT_FALSE(is_hashed_asset("jquery-min.js"));
    EXPECT_TRUE(etag_matches("\"a\", \"b\"", "\"b\""));
    EXPECT_TRUE(etag_matches("W/\"b\"", "\"b\""));
    EXPECT_TRUE(etag_matches("*", "\"b\""));
    EXPECT_FALSE(etag_matches("\"a\"", "\"b\""));
}

TEST(Log, KeyValueLinesWithQuoting) {
    std::vector<std::string> lines;
    log::set_sink([&](std::string_view line) { lines.emplace_back(line); });
    log::info("http.listen", {{"port", 8080}, {"note", "two words"}, {"ok", true}});
    log::debug("hidden");
    log::set_sink({});
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_TRUE(std::regex_search(lines[0], std::regex(
        R"(^ts=\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z level=info event=http.listen port=8080 note="two words" ok=true$)")))
        << lines[0];
}

}  // namespace
}  // namespace armd::api
