#include "device/command_error.hpp"

#include <algorithm>
#include <array>

namespace armd::device::errors {
namespace {

// One row per error status of firmware/core/fw_status.h, by name.
constexpr std::array<FirmwareErrorKind, FW_STATUS_COUNT - 1> kinds = {{
    {FW_ERR_CHECKSUM, "bad_checksum", "", true},
    {FW_ERR_LINE_TOO_LONG, "line_too_long", "", true},
    {FW_ERR_UNKNOWN_COMMAND, "unknown_command", "", false},
    {FW_ERR_MALFORMED, "malformed", "", true},
    {FW_ERR_CHANNEL, "channel_out_of_range", "channel", false},
    {FW_ERR_LIMITS, "pulse_out_of_limits", "pulse_us", false},
    {FW_ERR_BUDGET, "over_current_budget", "", false},
    {FW_ERR_LOCKED, "locked", "", false},
    {FW_ERR_SETTING, "invalid_setting", "value", false},
    {FW_ERR_EEPROM, "eeprom_write_failed", "", false},
}};

constexpr bool every_status_once() {
    for (int status = FW_OK + 1; status < FW_STATUS_COUNT; ++status) {
        if (std::count_if(kinds.begin(), kinds.end(), [&](const auto& k) { return k.status == status; }) != 1)
            return false;
    }
    return true;
}
static_assert(every_status_once(), "every firmware error status has exactly one row");

// A code this host does not know (a newer firmware); its status is not one of the enum's.
constexpr FirmwareErrorKind unknown_kind{FW_STATUS_COUNT, "firmware_error", "", false};

}  // namespace

const FirmwareErrorKind& firmware_error_kind(int code) {
    const auto it = std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) { return k.status == code; });
    return it == kinds.end() ? unknown_kind : *it;
}

Error firmware_error(int code, const std::string& text) {
    const auto& kind = firmware_error_kind(code);
    return Error{std::string(kind.code), "error:" + std::to_string(code) + " " + text, std::string(kind.field)};
}

std::vector<std::string> firmware_error_codes() {
    std::vector<std::string> codes{std::string(unknown_kind.code)};
    for (const auto& kind : kinds) codes.emplace_back(kind.code);
    return codes;
}

std::optional<fw_status> firmware_code(const Error& error) {
    if (!error.message.starts_with("error:")) return std::nullopt;
    const auto it = std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) { return k.code == error.code; });
    if (it == kinds.end()) return std::nullopt;
    return it->status;
}

}  // namespace armd::device::errors
