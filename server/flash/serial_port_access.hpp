#pragma once
// A serial port for flashing: can this process use it (answered without opening it: opening a
// BotBoarduino's port may reset the board), and the reset that starts the bootloader.
#include <boost/asio/awaitable.hpp>
#include <filesystem>
#include <sys/types.h>

#include "common/result.hpp"

namespace armd::flash {

// Error codes: "no_such_port"; "permission_denied" (naming the group that owns the port, the
// one to join); "port_busy" (naming the program that holds it open, other than `self`).
Status check_port_access(const std::filesystem::path& port, pid_t self);

// Leaves DTR low for avrdude's open to raise: the rising edge is what resets an Arduino into its
// bootloader. avrdude pulses DTR itself, but only where the port has modem lines (a pty has
// none), and a port last closed with HUPCL cleared (as armd leaves it) kept DTR high, so its open
// alone would reset nothing. Opens the port, sets HUPCL and closes it, then waits as long as
// avrdude holds DTR low (250 ms). Error code "open_failed".
boost::asio::awaitable<Status> drop_dtr(const std::filesystem::path& port);

}  // namespace armd::flash
