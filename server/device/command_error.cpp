#include "device/command_error.hpp"

#include <array>
#include <string_view>

namespace armd::device::errors {
namespace {

// Indexed by the firmware's code, 1..10.
constexpr std::array<std::string_view, 11> code_names = {
    "firmware_error",      "bad_checksum",        "line_too_long",       "unknown_command",
    "malformed",           "channel_out_of_range", "pulse_out_of_limits", "over_current_budget",
    "locked",              "invalid_setting",     "eeprom_write_failed"};

}  // namespace

Error firmware_error(int code, const std::string& text) {
    const bool known = code > 0 && code < static_cast<int>(code_names.size());
    const auto name = code_names[known ? static_cast<std::size_t>(code) : 0];
    return make_error(std::string(name), "error:" + std::to_string(code) + " " + text);
}

std::optional<int> firmware_code(const Error& error) {
    if (!error.message.starts_with("error:")) return std::nullopt;
    for (std::size_t code = 0; code < code_names.size(); ++code) {
        if (error.code == code_names[code]) return std::stoi(error.message.substr(6));
    }
    return std::nullopt;
}

}  // namespace armd::device::errors
