#pragma once
// The WebSocket handshake every client of /ws goes through, for programs that keep their own
// streams: connect, authenticate with the token, subscribe, skip to the server's "subscribed".
#include <boost/asio/awaitable.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/websocket/stream.hpp>
#include <cstdint>
#include <string>

namespace bench {

using WsStream = boost::beast::websocket::stream<boost::beast::tcp_stream>;

// False when the token is refused; throws on a transport error or a close.
boost::asio::awaitable<bool> connect_and_subscribe(WsStream& ws, std::uint16_t port, std::string token,
                                                   std::string subscribe_message);

}  // namespace bench
