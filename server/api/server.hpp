#pragma once
// The front door: HTTP/1.1 and one WebSocket on a caller's io_context, single-threaded. The app
// builds it, registers routes, WS topics and WS message handlers, then starts it:
//
//   armd::api::Server server(io, config, token);
//   server.router().add("POST", "/api/estop", {.summary = "Emergency stop",
//                                              .access = armd::api::Access::emergency}, handler);
//   server.hub().add_topic("ir", armd::api::TopicKind::sample);
//   server.on_ws_message("jog_keepalive", [&](armd::api::WsContext& ws, const json& msg) { ... });
//   if (auto started = server.start(); !started) { ... }   // binds, listens
//   io.run();   // server.stop() from a signal handler lets in-flight responses finish
#include <boost/asio/awaitable.hpp>
#include <boost/asio/io_context.hpp>
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "api/config.hpp"
#include "api/control_lease.hpp"
#include "api/metrics.hpp"
#include "api/request_context.hpp"
#include "api/response.hpp"
#include "api/router.hpp"
#include "api/ws_hub.hpp"
#include "common/result.hpp"

namespace armd::api {

struct ServerState;

// What a WS message handler knows about the client that sent it.
struct WsContext {
    std::uint64_t session_id;
    std::function<void(const nlohmann::json&)> reply;  // queued to this client only
};
// Handlers run only for sessions that authenticated with the token; messages of a type with no
// handler get an `{"type":"error","code":"unknown_type"}` reply.
using WsHandler = std::function<void(WsContext&, const nlohmann::json& message)>;

class Server {
public:
    Server(boost::asio::io_context& io, ServerConfig config, std::string api_token);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    Router& router();
    Hub& hub();
    Metrics& metrics();
    ControlLease& lease();
    void on_ws_message(std::string type, WsHandler handler);

    // Opens the web root and loads the TLS files (if configured), then listens. Errors:
    // bad_config, tls_failed, listen_failed.
    Status start();
    // The bound port (the ephemeral one when config.port is 0); 0 before start.
    std::uint16_t port() const;
    // Stops accepting, closes idle connections and WebSockets (going away), lets requests in
    // flight finish. io_context::run() returns once they have, if the app has no other work.
    void stop();

    // A request that arrived another way than HTTP (over MQTT): the same pipeline an HTTP
    // request goes through (Host, token, lease, body, route), so its rules cannot differ.
    boost::asio::awaitable<Response> handle(RequestContext& ctx);

    // `{"held", "holder", "expires_in_ms", "timeout_ms"}` for status routes; never the lease id.
    nlohmann::json lease_state() const;

private:
    std::shared_ptr<ServerState> state_;
};

}  // namespace armd::api
