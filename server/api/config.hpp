#pragma once
// Everything an operator can tune about the front door. Defaults suit a loopback appliance.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace armd::api {

using std::chrono::milliseconds;

struct Limits {
    std::size_t max_header_bytes = 8 * 1024;  // beyond: 431
    std::size_t max_body_bytes = 64 * 1024;   // beyond: 413
    // A request whose first byte arrived must be complete within this (slow-loris guard).
    milliseconds read_timeout{10'000};
    // A keep-alive connection with no request in flight is closed after this.
    milliseconds idle_timeout{60'000};
    milliseconds write_timeout{10'000};
    std::size_t max_connections = 256;  // HTTP and WebSocket together (a few hundred viewers); beyond: 503
    std::size_t ws_max_message_bytes = 16 * 1024;
    milliseconds ws_auth_timeout{5'000};  // the first WS message must authenticate within this
    std::size_t ws_event_queue = 256;     // queued event frames per client before it is dropped
    // How long a dropped or stopped WS client gets to complete the close handshake.
    milliseconds ws_close_timeout{2'000};
};

// Repeated bad tokens from one address: the first `free_failures` are answered at once, then each
// further 401 waits base_delay doubled per failure up to max_delay; from `block_after` failures
// on the address gets 429. One failure is forgiven per `decay`.
struct AuthThrottleConfig {
    std::size_t free_failures = 3;
    milliseconds base_delay{250};
    milliseconds max_delay{4'000};
    std::size_t block_after = 10;
    milliseconds decay{60'000};
};

struct ServerConfig {
    std::string address = "127.0.0.1";
    std::uint16_t port = 8080;  // 0 picks an ephemeral port (tests)
    std::filesystem::path web_root;  // empty: no static files
    bool public_reads = false;       // Access::public_read routes need no token
    std::vector<std::string> allowed_origins;  // besides the server's own, e.g. "http://arm.local"
    // Host names the server answers to besides IP literals and localhost (api/host_policy.hpp):
    // the machine's own names and each --allow-host.
    std::vector<std::string> allowed_hosts;
    milliseconds lease_timeout{10'000};        // a lease without activity ends after this
    Limits limits;
    AuthThrottleConfig auth_throttle;
};

}  // namespace armd::api
