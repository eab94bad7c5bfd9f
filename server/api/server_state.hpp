#pragma once
// Internal: what every session shares. Sessions hold it by shared_ptr so it outlives the Server
// object if a connection is still closing.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "api/auth_throttle.hpp"
#include "api/config.hpp"
#include "api/control_lease.hpp"
#include "api/metrics.hpp"
#include "api/router.hpp"
#include "api/server.hpp"
#include "api/static_files.hpp"
#include "api/ws_hub.hpp"

namespace armd::api {

// A connection the server can ask to wind down on stop().
class Session {
public:
    virtual ~Session() = default;
    virtual void shutdown() = 0;
};

struct ServerState : std::enable_shared_from_this<ServerState> {
    ServerState(boost::asio::io_context& io, ServerConfig config, std::string api_token);

    std::uint64_t add_session(const std::shared_ptr<Session>& session);
    void remove_session(std::uint64_t id);
    std::size_t session_count() const { return sessions_.size(); }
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
    boost::asio::steady_timer lease_timer;
    bool lease_timer_armed = false;
    bool stopping = false;
    Gauge& connections;
    Gauge& ws_clients;

private:
    std::map<std::uint64_t, std::weak_ptr<Session>> sessions_;
    std::uint64_t next_session_id_ = 1;

    friend class Server;
};

}  // namespace armd::api
