#pragma once
// Internal: what every session shares. Sessions hold it by shared_ptr so it outlives the Server
// object if a connection is still closing.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ssl/context.hpp>
#include <boost/asio/steady_timer.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "api/admission.hpp"
#include "api/auth_throttle.hpp"
#include "api/config.hpp"
#include "api/control_lease.hpp"
#include "api/metrics.hpp"
#include "api/router.hpp"
#include "api/server.hpp"
#include "api/static_files.hpp"
#include "api/ws_hub.hpp"

namespace armd::api {

// Why the server ended a connection early, counted in armd_connections_closed_total{reason}.
enum class CloseReason {
    displaced_peer,    // its address's cap of unauthenticated connections, for a newcomer
    displaced_global,  // max_connections, for a newcomer
    refused_peer,      // a newcomer over its address's cap, nothing of that address could give way
    refused_full,      // a newcomer at max_connections, nothing could give way
    header_timeout,
    body_timeout,
    idle_timeout,
    ws_auth_timeout,
    ws_idle_timeout,  // no pong, nothing at all, for ws_idle_timeout
    tls_failed,       // a TLS handshake that failed (a client refusing the certificate, garbage)
};

struct ServerState : std::enable_shared_from_this<ServerState> {
    ServerState(boost::asio::io_context& io, ServerConfig config, std::string api_token);

    // For a newcomer from `peer`: false if it must be closed unserved.
    bool admit(const std::string& peer);
    std::uint64_t add_session(const std::shared_ptr<Session>& session, std::string peer);
    void remove_session(std::uint64_t id);
    std::size_t session_count() const { return admission_.size(); }
    void count_close(CloseReason reason);
    // Re-arms the expiry timer so a timed-out lease is noticed (and published) on time.
    void watch_lease();
    nlohmann::json lease_json();

    boost::asio::io_context& io;
    ServerConfig config;
    std::string token;
    Router router;
    Hub hub;
    ControlLease lease;
    AuthThrottle throttle;
    Metrics metrics;
    std::optional<StaticFiles> static_files;
    std::map<std::string, WsHandler, std::less<>> ws_handlers;
    std::set<std::uint64_t> ws_authenticated;  // sessions a lease may be bound to
    std::optional<boost::asio::ip::tcp::acceptor> acceptor;
    std::optional<boost::asio::ssl::context> tls;  // set when config.tls is: the port speaks TLS
    boost::asio::steady_timer lease_timer;
    bool lease_timer_armed = false;
    bool stopping = false;
    Gauge& connections;
    Gauge& ws_clients;

private:
    Admission admission_;
    std::vector<Counter*> closed_;  // by CloseReason

    friend class Server;
};

}  // namespace armd::api
