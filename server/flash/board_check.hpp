#pragma once
// After a flash the board starts the new program by itself (the bootloader times out into it);
// armd's firmware says which it is in its banner. The check waits for the link, stopped for the
// flash and started again after it, to finish a handshake (which needs a banner), and compares
// versions.
#include <boost/asio/awaitable.hpp>
#include <chrono>
#include <optional>
#include <string>

#include "device/device.hpp"

namespace armd::flash {

// `device`: connecting to the flashed port since the flash ended (not still up from before it).
// Returns the board's version. Error codes: "no_banner" (nothing started within the time, or
// not armd's firmware), "version_mismatch".
boost::asio::awaitable<Result<std::string>> check_flashed_board(device::Device& device,
                                                                const std::optional<std::string>& expected,
                                                                std::chrono::milliseconds timeout);

}  // namespace armd::flash
