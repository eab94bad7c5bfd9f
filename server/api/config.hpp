#pragma once
// Everything an operator can tune about the front door. Defaults suit a loopback appliance.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace armd::api {

using std::chrono::milliseconds;

struct Limits {
    std::size_t max_header_bytes = 8 * 1024;  // beyond: 431
    std::size_t max_body_bytes = 64 * 1024;   // beyond: 413
    // Slow-loris guard: a new connection's first request, and a later request once its first
    // byte arrived, must have sent its whole header within this. A browser sends the header in
    // one piece right after connecting, so a few seconds are generous.
    milliseconds header_timeout{5'000};
    // Once the header is in, the body (at most max_body_bytes) must follow within this.
    milliseconds body_timeout{10'000};
    // A kept-alive connection with no request in flight is closed after this. The page polls
    // /api/status every 3 s (every 1 s without its stream) and renews its lease every 5 s, so its
    // connections stay busy well inside it; a browser reopens one it finds closed.
    milliseconds idle_timeout{15'000};
    milliseconds write_timeout{10'000};
    // HTTP and WebSocket together (a few hundred viewers). At the limit a newcomer takes the slot
    // of a connection that has not authenticated (or an idle one that has); if none can give way
    // it is closed unanswered. Docs: docs/server.md "Connections".
    std::size_t max_connections = 256;
    // Connections that have not (yet) presented the token, per peer address: an address can hold
    // only this many before its own oldest gives way. Authenticated ones count only against
    // max_connections, so many viewers behind one address (localhost, a proxy) are fine.
    std::size_t max_anonymous_per_peer = 32;
    // An anonymous connection this young does not count against its address yet: two hundred
    // viewers behind one address reconnecting at once (after a restart) each authenticate within
    // milliseconds, and meanwhile a burst from one address is held by max_connections.
    milliseconds anonymous_grace{1'000};
    std::size_t ws_max_message_bytes = 16 * 1024;
    milliseconds ws_auth_timeout{5'000};  // the first WS message must authenticate within this
    // A WebSocket silent for half of this is pinged; one that sends nothing at all, not even the
    // pong, for the whole of it is cut off (Beast's idle timeout with keep-alive pings).
    milliseconds ws_idle_timeout{20'000};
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

// A certificate chain (PEM, the server's own first) and its private key (PEM, unencrypted).
struct TlsFiles {
    std::filesystem::path certificate;
    std::filesystem::path key;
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
    // Set: the port speaks HTTPS and wss: only; a plain-HTTP request on it is redirected (GET,
    // HEAD) or refused (docs/server.md "HTTPS").
    std::optional<TlsFiles> tls;
    milliseconds lease_timeout{10'000};        // a lease without activity ends after this
    Limits limits;
    AuthThrottleConfig auth_throttle;
};

}  // namespace armd::api
