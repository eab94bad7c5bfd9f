#pragma once
// The test side of HTTPS: a self-signed certificate made for the test (OpenSSL, no files
// shipped), and clients that verify the server against it as a browser would, behind a
// Beast-free header like test_client.hpp.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "test_client.hpp"

namespace armd::api::test {

struct TestCertificate {
    std::filesystem::path certificate;  // PEM, self-signed, for IP:127.0.0.1 and DNS:localhost
    std::filesystem::path key;          // PEM, P-256
};

// Writes <dir>/<stem>.crt and <dir>/<stem>.key, valid from a minute ago for a day.
TestCertificate make_test_certificate(const std::filesystem::path& dir, const std::string& stem);

// One request over TLS on a fresh connection (Connection: close), the server verified against
// `trusted` for 127.0.0.1. Status 0 if the handshake or the request failed (see `failure`).
HttpReply https_request(std::uint16_t port, const std::filesystem::path& trusted,
                        const std::string& method, const std::string& target,
                        const Headers& headers = {}, std::string* failure = nullptr);

// A wss: client on /ws.
class WssClient {
public:
    WssClient();
    ~WssClient();
    // TLS and WebSocket handshakes; the HTTP status of the answer (101 on success), 0 if TLS
    // itself failed.
    int connect(std::uint16_t port, const std::filesystem::path& trusted,
                const std::optional<std::string>& origin = std::nullopt);
    void send(const nlohmann::json& message);
    // The next message of `type` (or a topic message of that topic); nullopt on close or deadline.
    std::optional<nlohmann::json> read_type(const std::string& type,
                                            std::chrono::milliseconds timeout = 5s);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace armd::api::test
