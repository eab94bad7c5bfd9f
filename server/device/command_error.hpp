#pragma once
// How a command can fail, as armd::Error codes callers can switch on.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.hpp"
#include "fw_status.h"

namespace armd::device::errors {

inline constexpr const char* timeout = "timeout";          // no reply within the command timeout
inline constexpr const char* link_down = "link_down";      // not connected, or lost while waiting
inline constexpr const char* board_reset = "board_reset";  // the board restarted under the command
inline constexpr const char* invalid_argument = "invalid_argument";  // refused before the wire
// The board connected cannot do it (an SSC-32U asked for armd firmware's settings, say).
inline constexpr const char* unsupported = "board_unsupported";
// An SSC-32U's pulses read back other than sent, again after every resend.
inline constexpr const char* readback_mismatch = "readback_mismatch";

// What the host makes of one firmware status (docs/protocol.md).
struct FirmwareErrorKind {
    fw_status status;
    std::string_view code;   // the stable API error code, "pulse_out_of_limits" for FW_ERR_LIMITS
    std::string_view field;  // the command's field at fault, empty if none is
    bool garbled;            // the host never sends such a line: the wire changed it, send it again
};

// The kind of an error:<code> reply; codes the table does not know come out as "firmware_error".
const FirmwareErrorKind& firmware_error_kind(int code);
Error firmware_error(int code, const std::string& text);
// Every API code firmware_error can give, the unknown one's included: what a route that sends
// lines to the board lists among its errors.
std::vector<std::string> firmware_error_codes();
// The firmware's status behind an Error made by firmware_error, if it is one.
std::optional<fw_status> firmware_code(const Error& error);

}  // namespace armd::device::errors
