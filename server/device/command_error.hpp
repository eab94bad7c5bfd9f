#pragma once
// How a command can fail, as armd::Error codes callers can switch on.
#include <optional>
#include <string>

#include "common/result.hpp"

namespace armd::device::errors {

inline constexpr const char* timeout = "timeout";          // no reply within the command timeout
inline constexpr const char* link_down = "link_down";      // not connected, or lost while waiting
inline constexpr const char* board_reset = "board_reset";  // the board restarted under the command
inline constexpr const char* invalid_argument = "invalid_argument";  // refused before the wire

// error:<code> from the firmware: "pulse_out_of_limits" for 6 and so on (docs/protocol.md).
Error firmware_error(int code, const std::string& text);
// The firmware's numeric code behind an Error made by firmware_error, if it is one.
std::optional<int> firmware_code(const Error& error);

}  // namespace armd::device::errors
