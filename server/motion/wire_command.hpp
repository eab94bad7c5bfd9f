#pragma once
// A step in the firmware's SSC-32 move grammar (docs/protocol.md), e.g. `#1P1700S500#2P1420S600`
// or `#1P1700#2P1420T340`. Without the `N<seq> ` prefix and `*crc` suffix: the device layer adds
// those, and they take 12 of the line's 80 bytes.
#include <string>

#include "motion/motion_plan.hpp"

namespace armd::motion {

inline constexpr std::size_t kMaxCommandBytes = 80 - 12;

std::string wire_command(const MotionStep& step);

}  // namespace armd::motion
