// HTTPS and wss: with a certificate made by the test, verified by the client as a browser
// verifies it; plain HTTP on that port redirected or refused; bad files refused at start.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "test_client.hpp"
#include "test_server.hpp"
#include "tls_client.hpp"

namespace armd::api::test {
namespace {

namespace fs = std::filesystem;

class Tls : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("armd_tls_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        cert_ = make_test_certificate(dir_, "server");
    }
    void TearDown() override { fs::remove_all(dir_); }

    // The test config's 300 ms header timeout covers detection, handshake and the first header
    // together; a TLS handshake under a sanitiser on a busy machine needs more.
    ServerConfig tls_config() const {
        ServerConfig config = test_config();
        config.tls = TlsFiles{cert_.certificate, cert_.key};
        config.limits.header_timeout = std::chrono::seconds(3);
        return config;
    }

    static Headers with_token() { return {{"X-Api-Key", kToken}}; }

    fs::path dir_;
    TestCertificate cert_;
};

TEST_F(Tls, ServesHttpsThatTheClientVerifies) {
    TestServer ts(tls_config());
    std::string failure;
    const auto health = https_request(ts.port(), cert_.certificate, "GET", "/api/health", {}, &failure);
    ASSERT_EQ(health.status, 200) << failure;
    EXPECT_EQ(health.json()["status"], "ok");
    const auto stopped = https_request(ts.port(), cert_.certificate, "POST", "/api/estop", with_token());
    EXPECT_EQ(stopped.status, 200);
    EXPECT_EQ(stopped.json()["stopped"], true);

    // A client that does not trust the certificate gets no answer at all, and the server counts
    // the handshake it refused.
    const auto other = make_test_certificate(dir_, "other");
    EXPECT_EQ(https_request(ts.port(), other.certificate, "GET", "/api/health", {}, &failure).status, 0);
    EXPECT_NE(failure.find("certificate verify failed"), std::string::npos) << failure;
    const auto metrics = https_request(ts.port(), cert_.certificate, "GET", "/metrics", with_token());
    EXPECT_NE(metrics.body.find(R"(armd_connections_closed_total{reason="tls_failed"} 1)"), std::string::npos)
        << metrics.body;
}

TEST_F(Tls, PlainHttpIsRedirectedOrRefused) {
    TestServer ts(tls_config());
    const auto page = http_request(ts.port(), "GET", "/index.html?x=1");
    EXPECT_EQ(page.status, 308);
    EXPECT_EQ(page.header("location"), "https://127.0.0.1:" + std::to_string(ts.port()) + "/index.html?x=1");
    EXPECT_EQ(page.error_code(), "https_required");

    // A request that carries the token, or changes anything, is refused: following a redirect
    // would hide that its token already crossed the network in clear text.
    const auto read = http_request(ts.port(), "GET", "/api/echo/1", with_token());
    EXPECT_EQ(read.status, 400);
    EXPECT_EQ(read.error_code(), "https_required");
    const auto stop = http_request(ts.port(), "POST", "/api/estop", with_token());
    EXPECT_EQ(stop.status, 400);
    EXPECT_EQ(stop.error_code(), "https_required");

    WsClient ws;
    EXPECT_EQ(ws.connect(ts.port()), 400);

    // A name the server does not answer to is refused before any redirect could point at it.
    const auto rebound = http_request(ts.port(), "GET", "/", {{"Host", "evil.example"}});
    EXPECT_EQ(rebound.status, 421);
}

TEST_F(Tls, TheWebSocketRunsOverTls) {
    TestServer ts(tls_config(), [](Server& server) { server.hub().add_topic("job", TopicKind::event); });
    const std::string own = "https://127.0.0.1:" + std::to_string(ts.port());
    WssClient ws;
    ASSERT_EQ(ws.connect(ts.port(), cert_.certificate, own), 101);
    ws.send({{"type", "auth"}, {"token", kToken}});
    ASSERT_TRUE(ws.read_type("auth_ok"));
    ws.send({{"type", "subscribe"}, {"topics", {"job"}}});
    ASSERT_TRUE(ws.read_type("subscribed"));
    ts.on_io([&] { (void)ts.server().hub().publish("job", {{"state", "running"}}); });
    const auto event = ws.read_type("job");
    ASSERT_TRUE(event);
    EXPECT_EQ((*event)["data"]["state"], "running");

    // The page's own origin is https: now; the same name over http: is another site.
    WssClient foreign;
    EXPECT_EQ(foreign.connect(ts.port(), cert_.certificate, "http://127.0.0.1:" + std::to_string(ts.port())), 403);
}

TEST_F(Tls, AConnectionThatNeverFinishesItsHandshakeIsClosed) {
    ServerConfig config = tls_config();
    config.limits.header_timeout = std::chrono::milliseconds(300);
    TestServer ts(config);
    RawConnection silent(ts.port());
    EXPECT_TRUE(silent.closed_within(5s));
    RawConnection stalled(ts.port());
    stalled.send(std::string("\x16\x03\x01\x02\x00", 5));  // a ClientHello's record header, then nothing
    EXPECT_TRUE(stalled.closed_within(5s));
    RawConnection garbage(ts.port());
    garbage.send(std::string("\x16\x03\x01\x00\x05hello", 10));
    EXPECT_TRUE(garbage.closed_within(5s));
}

TEST_F(Tls, FilesThatCannotServeStopTheStart) {
    auto start_error = [](ServerConfig config) -> Error {
        boost::asio::io_context io;
        Server server(io, std::move(config), kToken);
        auto started = server.start();
        return started ? Error{} : started.error();
    };
    ServerConfig missing = tls_config();
    missing.tls->certificate = dir_ / "nope.crt";
    const Error no_file = start_error(missing);
    EXPECT_EQ(no_file.code, "tls_failed");
    EXPECT_NE(no_file.message.find("nope.crt"), std::string::npos) << no_file.message;

    ServerConfig mismatched = tls_config();
    mismatched.tls->key = make_test_certificate(dir_, "other").key;
    const Error wrong_key = start_error(mismatched);
    EXPECT_EQ(wrong_key.code, "tls_failed");
    EXPECT_NE(wrong_key.message.find("other.key"), std::string::npos) << wrong_key.message;

    ServerConfig not_pem = tls_config();
    not_pem.tls->certificate = dir_ / "text.crt";
    std::ofstream(not_pem.tls->certificate) << "not a certificate\n";
    EXPECT_EQ(start_error(not_pem).code, "tls_failed");
}

TEST_F(Tls, TheContractDeclaresThePlainHttpAnswers) {
    TestServer ts(tls_config());
    const auto doc = https_request(ts.port(), cert_.certificate, "GET", "/api/openapi.json").json();
    const auto& health = doc["paths"]["/api/health"]["get"]["responses"];
    EXPECT_EQ(health["308"]["x-armd-codes"], nlohmann::json({"https_required"}));
    EXPECT_EQ(health["400"]["x-armd-codes"], nlohmann::json({"https_required"}));
    const auto& estop = doc["paths"]["/api/estop"]["post"]["responses"];
    EXPECT_FALSE(estop.contains("308"));
    EXPECT_TRUE(estop["400"]["x-armd-codes"].get<std::vector<std::string>>().size() >= 1);

    TestServer plain;
    const auto plain_doc = http_request(plain.port(), "GET", "/api/openapi.json").json();
    EXPECT_FALSE(plain_doc["paths"]["/api/health"]["get"]["responses"].contains("308"));
}

}  // namespace
}  // namespace armd::api::test
