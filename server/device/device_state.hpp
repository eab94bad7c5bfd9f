#pragma once
// The one authoritative copy of what the host knows about the board. Only the Device writes it;
// everyone else reads snapshots handed to subscribers.
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "device/board_url.hpp"
#include "device/device_messages.hpp"
#include "device/ir_ring.hpp"

namespace armd::device {

enum class LinkState { disconnected, connecting, ready, fault };

std::string_view to_string(LinkState state);

struct LinkCounters {
    std::uint64_t bad_crc = 0;          // device lines discarded for their checksum
    std::uint64_t timeouts = 0;         // commands that got no reply in time
    std::uint64_t firmware_errors = 0;  // commands answered error:<code>
    std::uint64_t resends = 0;          // lines sent again because the board could not read them
    std::uint64_t resets = 0;           // banners seen (every board start)
    std::uint64_t disconnects = 0;      // links lost after opening
    std::uint64_t status_reports = 0;
    std::uint64_t ir_samples = 0;
    std::uint64_t bytes_received = 0;
    std::uint64_t bytes_sent = 0;
};

struct DeviceState {
    BoardKind board = BoardKind::botboarduino;
    std::uint32_t baud = 0;  // the rate the link runs at; 0 before a board answered
    LinkState link = LinkState::disconnected;
    std::string reason;  // why the link is in its state, for people
    std::optional<BannerLine> banner;

    FirmwareState firmware = FirmwareState::idle;
    std::array<std::uint16_t, channel_count> pulses_us{};  // 0 = limp
    std::array<bool, channel_count> moving{};
    // Joint angles (radians, chain order) and gripper opening through the arm's calibration;
    // empty for a limp channel.
    std::array<std::optional<double>, 5> joint_rad{};
    std::optional<double> gripper_width_m;
    std::uint32_t board_time_ms = 0;
    std::optional<AlarmLine> last_alarm;

    IrRing ir;
    LinkCounters counters;
    std::uint64_t version = 0;  // bumped on every change

    bool any_moving() const;
};

}  // namespace armd::device
