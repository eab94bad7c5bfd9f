#pragma once
// Internal: hands an upgraded HTTP connection to the WebSocket session. Beast types appear here,
// so only http_session.cpp and websocket_session.cpp include it.
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/ssl/ssl_stream.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>

#include <memory>
#include <string>

namespace armd::api {

struct ServerState;

using UpgradeRequest = boost::beast::http::request<boost::beast::http::string_body>;

void start_websocket_session(const std::shared_ptr<ServerState>& state,
                             boost::beast::tcp_stream stream, UpgradeRequest upgrade,
                             std::string client_address);
// The same over TLS (wss:).
void start_websocket_session(const std::shared_ptr<ServerState>& state,
                             boost::beast::ssl_stream<boost::beast::tcp_stream> stream,
                             UpgradeRequest upgrade, std::string client_address);

}  // namespace armd::api
