#pragma once
// Clients for the integration tests: one HTTP request per connection, and a WebSocket. Every
// read has a deadline; nothing sleeps. With ARMD_CONTRACT_LOG set, every answer and WebSocket
// message (both ways) is appended to that file for the contract tests (tests/contract).
#include <chrono>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace armd::app::test {

using namespace std::chrono_literals;
using Headers = std::vector<std::pair<std::string, std::string>>;

struct Reply {
    int status = 0;  // 0: no answer
    std::string content_type;
    std::string body;
    nlohmann::json json() const;
    std::string code() const;  // error.code, "" if none
};

// A loopback port nobody holds right now, below the kernel's ephemeral range so that no outgoing
// connection can take it; another test's server may still bind it first, which its failed start
// then reports.
std::uint16_t free_loopback_port();

// `source` picks the client's loopback address (the auth throttle counts per address).
Reply http(std::uint16_t port, const std::string& method, const std::string& target, const Headers& headers = {},
           const std::string& body = {}, const std::string& source = "127.0.0.1");

class WebSocket {
public:
    WebSocket();
    ~WebSocket();
    bool connect(std::uint16_t port, const std::string& origin);
    void send(const nlohmann::json& message);
    std::optional<nlohmann::json> read(std::chrono::milliseconds timeout = 5s);
    // Reads until a frame of `topic` (or a message of that type) arrives.
    std::optional<nlohmann::json> read_topic(const std::string& topic, std::chrono::milliseconds timeout = 10s);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace armd::app::test
