#pragma once
// Typed forms of the lines the firmware sends (docs/protocol.md, "Replies" and "Lines the
// firmware sends unasked"). Parsing is pure so that the simulator and tests share it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace armd::device {

inline constexpr int channel_count = 6;

enum class FirmwareState { idle, run, estop, alarm };

struct ReplyLine {
    bool ok = false;
    int code = 0;  // the firmware's error code when !ok
    std::optional<std::uint16_t> seq;
    std::string text;
};

struct BannerLine {
    std::string firmware_version;
    int protocol = 0;
    int channels = 0;
    std::string caps;
    std::string reset_cause;
};

struct StatusLine {
    FirmwareState state = FirmwareState::idle;
    std::array<std::uint16_t, channel_count> pulses_us{};
    std::array<bool, channel_count> moving{};
    std::uint16_t ir_raw = 0;
    std::uint32_t ir_time_ms = 0;
    std::uint32_t now_ms = 0;
};

struct IrLine {
    std::uint16_t raw = 0;
    std::uint32_t time_ms = 0;
};

struct AlarmLine {
    int code = 0;
    std::string text;
};

// Anything else: output of a command (`+`, `VER`'s text, `$$` settings).
struct TextLine {
    std::string text;
};

using DeviceLine = std::variant<ReplyLine, BannerLine, StatusLine, IrLine, AlarmLine, TextLine>;

// The body of a line whose CRC already checked out.
DeviceLine parse_device_line(std::string_view body);

std::string_view to_string(FirmwareState state);

}  // namespace armd::device
