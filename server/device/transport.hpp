#pragma once
// Opening a board by URL: "tcp://host:port" (ser2net-style bridges, armsim --tcp), a pseudo-
// terminal path (armsim's pty: libserialport refuses ptys, so termios raw mode + Asio), or a
// serial port path (libserialport: 115200 8N1, exclusive).
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <memory>
#include <string>

#include "common/result.hpp"
#include "device/byte_stream.hpp"

namespace armd::device {

enum class TransportKind { serial, pty, tcp };

// Error codes: "bad_url", "open_failed", "connect_failed".
boost::asio::awaitable<Result<std::unique_ptr<ByteStream>>> open_transport(const std::string& url);

// Which opener a URL goes to (a path is a pty when its device is a Unix98 pty slave).
TransportKind transport_kind(const std::string& url);

// Clears HUPCL, so DTR stays up when armd closes the port or dies: an Arduino resets when DTR
// rises, and a board that reset on every reconnect would drop its servos limp, and what the
// gripper holds, wherever the arm stands. Only the first open after the adapter appears resets
// it. False when the descriptor's termios cannot be changed.
bool keep_dtr_on_close(int fd);

// Implementations, one file each.
Result<std::unique_ptr<ByteStream>> open_pty(boost::asio::any_io_executor executor, const std::string& path);
Result<std::unique_ptr<ByteStream>> open_serial(boost::asio::any_io_executor executor, const std::string& path);
boost::asio::awaitable<Result<std::unique_ptr<ByteStream>>> open_tcp(const std::string& url);

}  // namespace armd::device
