#pragma once
// A group move in the firmware's SSC-32 grammar (docs/protocol.md), e.g. `#1P1700S500#2P1420S600`
// or `#1P1700#2P1420T340`: the one encoder of move lines. Without the `N<seq> ` prefix and
// `*crc` suffix: framing adds those, and they take 12 of the line's 80 bytes.
#include <chrono>
#include <span>
#include <string>

#include "arm/servo_target.hpp"

namespace armd::device {

inline constexpr std::size_t kMaxCommandBytes = 80 - 12;

// A duration of 0 leaves the T out: each channel's S sets the pace, or the move is immediate.
std::string move_command(std::span<const arm::ServoTarget> group, std::chrono::milliseconds duration);

}  // namespace armd::device
