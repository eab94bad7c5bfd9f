// HTTP over real sockets: routing, errors, static files, limits, keep-alive, stop, the
// generated OpenAPI document and the metrics text.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>

#include "api/openapi.hpp"
#include "test_client.hpp"
#include "test_server.hpp"

namespace armd::api::test {
namespace {

namespace fs = std::filesystem;
const Headers kAuth{{"X-Api-Key", kToken}};

TEST(Http, RoutesParamsQueryAndLiteralSiblings) {
    TestServer ts;
    auto reply = http_request(ts.port(), "GET", "/api/echo/a%20b?q=x+y&z", kAuth);
    ASSERT_EQ(reply.status, 200);
    EXPECT_EQ(reply.header("content-type"), "application/json");
    EXPECT_EQ(reply.json()["id"], "a b");
    EXPECT_EQ(reply.json()["q"], "x y");
    EXPECT_EQ(reply.json()["authenticated"], true);
    EXPECT_EQ(http_request(ts.port(), "GET", "/api/echo/stats", kAuth).json()["stats"], true);
}

TEST(Http, NotFoundMethodNotAllowedAndErrorShape) {
    TestServer ts;
    auto missing = http_request(ts.port(), "GET", "/api/nothing", kAuth);
    EXPECT_EQ(missing.status, 404);
    EXPECT_EQ(missing.error_code(), "not_found");
    EXPECT_TRUE(missing.json()["error"]["message"].is_string());
    auto wrong = http_request(ts.port(), "DELETE", "/api/echo/1", kAuth);
    EXPECT_EQ(wrong.status, 405);
    EXPECT_EQ(wrong.error_code(), "method_not_allowed");
    EXPECT_EQ(wrong.header("allow"), "GET, HEAD");
}

TEST(Http, JsonBodiesAndInvalidJson) {
    TestServer ts;
    auto echoed = http_request(ts.port(), "POST", "/api/echo", kAuth, R"({"a":[1,2]})");
    ASSERT_EQ(echoed.status, 200);
    EXPECT_EQ(echoed.json()["body"]["a"][1], 2);
    auto bad = http_request(ts.port(), "POST", "/api/echo", kAuth, "{not json");
    EXPECT_EQ(bad.status, 400);
    EXPECT_EQ(bad.error_code(), "invalid_json");
    auto empty = http_request(ts.port(), "POST", "/api/echo", kAuth);
    EXPECT_EQ(empty.status, 400);
    EXPECT_EQ(empty.error_code(), "invalid_json");
}

TEST(Http, HandlerExceptionIs500) {
    TestServer ts;
    auto reply = http_request(ts.port(), "GET", "/api/throw");
    EXPECT_EQ(reply.status, 500);
    EXPECT_EQ(reply.error_code(), "internal");
}

TEST(Http, KeepAliveAndPipelinedRequestsAnswerInOrder) {
    TestServer ts;
    RawConnection conn(ts.port());
    conn.send("GET /api/echo/1 HTTP/1.1\r\nHost: localhost\r\nX-Api-Key: " + std::string(kToken) +
              "\r\n\r\nGET /api/echo/2 HTTP/1.1\r\nHost: localhost\r\nX-Api-Key: " + kToken +
              "\r\n\r\nGET /api/nothing HTTP/1.1\r\nHost: localhost\r\n\r\n");
    EXPECT_EQ(conn.read_reply().json()["id"], "1");
    EXPECT_EQ(conn.read_reply().json()["id"], "2");
    EXPECT_EQ(conn.read_reply().status, 404);
    conn.send("GET /api/echo/3 HTTP/1.1\r\nHost: localhost\r\nX-Api-Key: " + std::string(kToken) + "\r\n\r\n");
    EXPECT_EQ(conn.read_reply().json()["id"], "3");
}

TEST(Http, AsyncHandlerCompletesLater) {
    TestServer ts;
    auto entered = ts.slow_entered();
    auto reply = std::async(std::launch::async, [&] { return http_request(ts.port(), "GET", "/api/slow"); });
    ASSERT_EQ(entered.wait_for(10s), std::future_status::ready);
    // Other clients are served while the slow one is parked.
    EXPECT_EQ(http_request(ts.port(), "GET", "/api/echo/x", kAuth).status, 200);
    ts.release_slow();
    EXPECT_EQ(reply.get().json()["slow"], "done");
}

TEST(Http, GracefulStopFinishesInFlightAndRefusesNew) {
    TestServer ts;
    RawConnection idle(ts.port());
    auto entered = ts.slow_entered();
    auto reply = std::async(std::launch::async, [&] { return http_request(ts.port(), "GET", "/api/slow"); });
    ASSERT_EQ(entered.wait_for(10s), std::future_status::ready);
    ts.stop();
    EXPECT_TRUE(idle.closed_within(5s));
    EXPECT_THROW(RawConnection refused(ts.port()), std::exception);
    ts.release_slow();
    auto finished = reply.get();
    EXPECT_EQ(finished.status, 200);
    EXPECT_EQ(finished.json()["slow"], "done");
    EXPECT_TRUE(ts.io_finished_within(10s));
}

TEST(Limits, OversizedHeadersAndBodies) {
    TestServer ts;
    auto big_header = http_request(ts.port(), "GET", "/api/echo/1",
                                   {{"X-Api-Key", kToken}, {"X-Filler", std::string(10000, 'a')}});
    EXPECT_EQ(big_header.status, 431);
    const std::string big_body = "{\"a\":\"" + std::string(70 * 1024, 'x') + "\"}";
    auto too_large = http_request(ts.port(), "POST", "/api/echo", kAuth, big_body);
    EXPECT_EQ(too_large.status, 413);
    EXPECT_EQ(too_large.error_code(), "payload_too_large");
}

TEST(Limits, MalformedRequestsAre400) {
    TestServer ts;
    for (const std::string garbage : {"GARBAGE\r\n\r\n", "GET / HTTP/9.9\r\n\r\n",
                                      "GET / HTTP/1.1\r\nBad Header\r\n\r\n",
                                      "POST /api/echo HTTP/1.1\r\nHost: localhost\r\nContent-Length: zz\r\n\r\n"}) {
        RawConnection conn(ts.port());
        conn.send(garbage);
        auto reply = conn.read_reply();
        EXPECT_EQ(reply.status, 400) << garbage;
        EXPECT_TRUE(conn.closed_within(5s)) << garbage;
    }
}

TEST(Limits, SlowAndIdleClientsAreClosed) {
    TestServer ts;  // header timeout 300 ms, idle 2 s
    RawConnection slow(ts.port());
    slow.send("GET /api/echo/1 HTTP/1.1\r\nHost: localhost\r\n");
    EXPECT_TRUE(slow.closed_within(5s));
    RawConnection idle(ts.port());
    idle.send("GET /api/throw HTTP/1.1\r\nHost: localhost\r\n\r\n");
    ASSERT_EQ(idle.read_reply().status, 500);
    EXPECT_TRUE(idle.closed_within(10s));
}

class StaticFilesOverHttp : public ::testing::Test {
protected:
    void SetUp() override {
        base_ = fs::temp_directory_path() / ("armd_web_" + std::to_string(::getpid()));
        fs::remove_all(base_);
        fs::create_directories(base_ / "web" / "assets");
        std::ofstream(base_ / "secret.txt") << "TOP-SECRET";
        std::ofstream(base_ / "web" / "index.html") << "<!doctype html><title>armd</title>";
        std::ofstream(base_ / "web" / "assets" / "app.3f9a2c1b.js") << "console.log(1)";
        std::ofstream(base_ / "web" / "style.css") << "body{}";
        fs::create_symlink(base_ / "secret.txt", base_ / "web" / "leak");
        ServerConfig config = test_config();
        config.web_root = base_ / "web";
        server_ = std::make_unique<TestServer>(config);
    }
    void TearDown() override {
        server_.reset();
        fs::remove_all(base_);
    }
    HttpReply raw_get(const std::string& target) {
        RawConnection conn(server_->port());
        conn.send("GET " + target + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
        return conn.read_reply();
    }
    fs::path base_;
    std::unique_ptr<TestServer> server_;
};

TEST_F(StaticFilesOverHttp, IndexMimeAndCacheHeaders) {
    auto index = http_request(server_->port(), "GET", "/");
    ASSERT_EQ(index.status, 200);
    EXPECT_EQ(index.header("content-type"), "text/html; charset=utf-8");
    EXPECT_EQ(index.header("cache-control"), "no-cache");
    EXPECT_EQ(index.body, "<!doctype html><title>armd</title>");
    auto js = http_request(server_->port(), "GET", "/assets/app.3f9a2c1b.js");
    EXPECT_EQ(js.header("content-type"), "text/javascript; charset=utf-8");
    EXPECT_EQ(js.header("cache-control"), "public, max-age=31536000, immutable");
    EXPECT_EQ(http_request(server_->port(), "GET", "/style.css").header("content-type"),
              "text/css; charset=utf-8");
    EXPECT_EQ(http_request(server_->port(), "GET", "/missing.css").status, 404);
    EXPECT_EQ(http_request(server_->port(), "GET", "/api/missing").error_code(), "not_found");
}

TEST_F(StaticFilesOverHttp, EtagRevalidatesWith304AndHeadHasNoBody) {
    auto first = http_request(server_->port(), "GET", "/index.html");
    const std::string etag = first.header("etag");
    ASSERT_FALSE(etag.empty());
    auto again = http_request(server_->port(), "GET", "/index.html", {{"If-None-Match", etag}});
    EXPECT_EQ(again.status, 304);
    EXPECT_TRUE(again.body.empty());
    EXPECT_EQ(http_request(server_->port(), "GET", "/index.html", {{"If-None-Match", "\"x\""}}).status, 200);
    RawConnection conn(server_->port());
    conn.send("HEAD /index.html HTTP/1.1\r\nHost: localhost\r\n\r\nGET /style.css HTTP/1.1\r\nHost: localhost\r\n\r\n");
    HttpReply head = conn.read_reply(5s, /*to_head=*/true);
    EXPECT_EQ(head.status, 200);
    EXPECT_EQ(head.header("content-length"), std::to_string(first.body.size()));
    // Had the HEAD answer carried a body, this response would not start where it should.
    EXPECT_EQ(conn.read_reply().body, "body{}");
}

TEST_F(StaticFilesOverHttp, TraversalAttemptsOverTheWire) {
    for (const std::string target :
         {"/../secret.txt", "/%2e%2e/secret.txt", "/%2e%2e%2fsecret.txt", "/..%2fsecret.txt",
          "/..%5csecret.txt", "/..\\secret.txt", "/assets/../../secret.txt",
          "/%252e%252e/secret.txt", "/%C0%AE%C0%AE/secret.txt", "/index.html%00", "/leak",
          "/%"}) {
        auto reply = raw_get(target);
        EXPECT_TRUE(reply.status == 400 || reply.status == 404) << target << " " << reply.status;
        EXPECT_EQ(reply.body.find("TOP-SECRET"), std::string::npos) << target;
    }
}

TEST(OpenApi, DocumentMatchesTheRouteTable) {
    TestServer ts;
    auto reply = http_request(ts.port(), "GET", "/api/openapi.json");
    ASSERT_EQ(reply.status, 200);
    const auto doc = reply.json();
    EXPECT_EQ(doc["openapi"], "3.1.0");
    std::size_t routes = 0;
    ts.on_io([&] {
        for (const Route& route : ts.server().router().routes()) {
            ++routes;
            std::string method = route.method;
            for (auto& c : method) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            ASSERT_TRUE(doc["paths"].contains(route.pattern)) << route.pattern;
            ASSERT_TRUE(doc["paths"][route.pattern].contains(method)) << route.method << " " << route.pattern;
            const auto& op = doc["paths"][route.pattern][method];
            EXPECT_EQ(op["summary"], route.meta.summary);
            EXPECT_EQ(op["x-armd-access"], access_name(route.meta.access));
            std::vector<std::string> documented;
            for (const auto& p : op.value("parameters", nlohmann::json::array())) {
                if (p["in"] == "path") documented.push_back(p["name"]);
            }
            EXPECT_EQ(documented, pattern_params(route.pattern)) << route.pattern;
            EXPECT_EQ(op["security"].empty(), route.meta.access == Access::open) << route.pattern;
        }
    });
    std::size_t operations = 0;
    for (const auto& [path, ops] : doc["paths"].items()) operations += ops.size();
    EXPECT_EQ(operations, routes);
    EXPECT_GE(routes, 10u);
}

TEST(Metrics, TextExpositionCountsRequests) {
    TestServer ts;
    http_request(ts.port(), "GET", "/api/echo/1", kAuth);
    http_request(ts.port(), "GET", "/api/nothing", kAuth);
    ts.on_io([&] { ts.server().metrics().gauge("armd_link_up", "Device link state").set(1); });
    auto reply = http_request(ts.port(), "GET", "/metrics", kAuth);
    ASSERT_EQ(reply.status, 200);
    EXPECT_EQ(reply.header("content-type"), "text/plain; version=0.0.4; charset=utf-8");
    EXPECT_NE(reply.body.find("armd_http_requests_total{method=\"GET\",route=\"/api/echo/{id}\",status=\"200\"} 1\n"),
              std::string::npos) << reply.body;
    EXPECT_NE(reply.body.find("route=\"unmatched\",status=\"404\"} 1\n"), std::string::npos);
    EXPECT_NE(reply.body.find("armd_link_up 1\n"), std::string::npos);
    EXPECT_NE(reply.body.find("# TYPE armd_ws_clients gauge\n"), std::string::npos);
    EXPECT_NE(reply.body.find("armd_http_request_duration_seconds_bucket{method=\"GET\",route=\"/api/echo/{id}\","
                              "le=\"+Inf\"} 1\n"),
              std::string::npos);
    EXPECT_NE(reply.body.find("armd_http_request_duration_seconds_count{method=\"GET\",route=\"/api/echo/{id}\"} 1\n"),
              std::string::npos);
    for (const char* figure : {"process_cpu_seconds_total ", "process_resident_memory_bytes ", "process_open_fds ",
                               "process_virtual_memory_bytes ", "process_start_time_seconds ", "armd_build_info{"})
        EXPECT_NE(reply.body.find(std::string("\n") + figure), std::string::npos) << figure;
    const std::regex sample(R"(^[a-zA-Z_:][a-zA-Z0-9_:]*(\{[a-zA-Z_][a-zA-Z0-9_]*="([^"\\]|\\.)*"(,[a-zA-Z_][a-zA-Z0-9_]*="([^"\\]|\\.)*")*\})? \S+$)");
    std::istringstream lines(reply.body);
    for (std::string line; std::getline(lines, line);) {
        if (line.starts_with("# HELP ") || line.starts_with("# TYPE ")) continue;
        EXPECT_TRUE(std::regex_match(line, sample)) << line;
    }
}

// Any token is a method to the parser; the label must not let a client add series at will.
TEST(Metrics, AnUnknownMethodIsCountedAsOther) {
    TestServer ts;
    RawConnection conn(ts.port());
    conn.send("BREW /api/echo/1 HTTP/1.1\r\nHost: localhost\r\n\r\n");
    ASSERT_EQ(conn.read_reply().status, 405);
    const std::string text = ts.on_io([&] { return ts.server().metrics().exposition(); });
    EXPECT_NE(text.find("armd_http_requests_total{method=\"other\",route=\"unmatched\",status=\"405\"} 1\n"),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("BREW"), std::string::npos);
}

}  // namespace
}  // namespace armd::api::test
