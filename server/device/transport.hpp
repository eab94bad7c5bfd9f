#pragma once
// Opening a board by URL: "tcp://host:port" (ser2net-style bridges, armsim --tcp), a pseudo-
// terminal path (armsim's pty: libserialport refuses ptys, so termios raw mode + Asio), or a
// serial port path (libserialport: 8N1, exclusive), at `baud` (armd's firmware: 115200).
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <memory>
#include <string>

#include "common/result.hpp"
#include "device/byte_stream.hpp"

namespace armd::device {

enum class TransportKind { serial, pty, tcp };

// Error codes: "bad_url", "open_failed", "connect_failed".
boost::asio::awaitable<Result<std::unique_ptr<ByteStream>>> open_transport(const std::string& url,
                                                                          std::uint32_t baud = 115200);

// Which opener a URL goes to (a path is a pty when its device is a Unix98 pty slave).
TransportKind transport_kind(const std::string& url);

// Clears HUPCL, so DTR stays up when armd closes the port or dies: an Arduino resets when DTR
// rises, and a board that reset on every reconnect would drop its servos limp, and what the
// gripper holds, wherever the arm stands. Only the first open after the adapter appears resets
// it. False when the descriptor's termios cannot be changed.
bool keep_dtr_on_close(int fd);

// Implementations, one file each.
// A pty carries its speed in its termios as a real port does, so a simulator can tell a client
// opened at the wrong one. Error code "bad_baud" for a rate termios has no constant for.
Result<std::unique_ptr<ByteStream>> open_pty(boost::asio::any_io_executor executor, const std::string& path,
                                             std::uint32_t baud);
Result<std::unique_ptr<ByteStream>> open_serial(boost::asio::any_io_executor executor, const std::string& path,
                                                std::uint32_t baud);
boost::asio::awaitable<Result<std::unique_ptr<ByteStream>>> open_tcp(const std::string& url);

}  // namespace armd::device
