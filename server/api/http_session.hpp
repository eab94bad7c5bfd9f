#pragma once
#include <boost/asio/ip/tcp.hpp>

#include <memory>
#include <string>

namespace armd::api {

struct ServerState;

// Serves one admitted connection from `peer`: keep-alive requests in order (pipelined ones wait
// in the read buffer), or a WebSocket upgrade on /ws.
void start_http_session(const std::shared_ptr<ServerState>& state,
                        boost::asio::ip::tcp::socket socket, std::string peer);

}  // namespace armd::api
