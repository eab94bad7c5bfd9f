#pragma once
// Plain Beast clients for the integration tests, behind a Beast-free header so each test file
// compiles quickly. Every blocking call has a deadline; nothing sleeps.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace armd::api::test {

using namespace std::chrono_literals;
using Headers = std::vector<std::pair<std::string, std::string>>;

struct HttpReply {
    int status = 0;  // 0: no answer (connection closed or deadline)
    std::map<std::string, std::string> headers;  // lower-case names
    std::string body;

    std::string header(const std::string& name) const;
    nlohmann::json json() const;
    std::string error_code() const;  // body's error.code, "" if none
};

// One request on a fresh connection (Connection: close).
HttpReply http_request(std::uint16_t port, const std::string& method, const std::string& target,
                       const Headers& headers = {}, const std::string& body = {},
                       const std::string& bind_address = "127.0.0.1");

// A TCP connection for hand-written bytes: traversal targets, pipelining, slow clients.
class RawConnection {
public:
    // From `bind_address` (any of 127/8 is loopback on Linux), so tests can be several peers.
    explicit RawConnection(std::uint16_t port, const std::string& bind_address = "127.0.0.1");
    ~RawConnection();
    void send(const std::string& bytes);
    // Parses one response off the connection; status 0 if none arrived in time. A response to
    // HEAD has no body whatever its Content-Length says, so the parser must be told.
    HttpReply read_reply(std::chrono::milliseconds timeout = 5s, bool to_head = false);
    // True if the server closes the connection within the timeout.
    bool closed_within(std::chrono::milliseconds timeout);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

class WsClient {
public:
    WsClient();
    ~WsClient();
    // Handshake on /ws; returns the HTTP status of the answer (101 on success). The Host is
    // 127.0.0.1:<port> unless `host` names another.
    int connect(std::uint16_t port, const std::optional<std::string>& origin = std::nullopt,
                const std::optional<std::string>& host = std::nullopt);
    void send(const nlohmann::json& message);
    void send_text(const std::string& text);
    // The next message, or nullopt on close/error/deadline (then see close_code()).
    std::optional<nlohmann::json> read(std::chrono::milliseconds timeout = 5s);
    // Reads until a message of `type` (or a topic message with `topic`) arrives.
    std::optional<nlohmann::json> read_type(const std::string& type,
                                            std::chrono::milliseconds timeout = 5s);
    bool closed() const;
    int close_code() const;  // the code of the close frame the server sent, 0 if none
    // Connects, authenticates and returns the auth_ok message.
    nlohmann::json authenticate(std::uint16_t port, const std::string& token);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace armd::api::test
