#pragma once
#include <boost/asio/ip/tcp.hpp>

#include <memory>

namespace armd::api {

struct ServerState;

// Serves one connection: keep-alive requests in order (pipelined ones wait in the read buffer),
// a WebSocket upgrade on /ws, or, when `over_limit`, a single 503 before closing.
void start_http_session(const std::shared_ptr<ServerState>& state,
                        boost::asio::ip::tcp::socket socket, bool over_limit);

}  // namespace armd::api
