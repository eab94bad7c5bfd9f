#pragma once
// What the handshake writes to the board: the arm's pulse limits and moving currents, the
// supply budget, the host watchdog and the report period. The server checks limits before a
// command leaves; the firmware checks them again with these values.
#include <array>
#include <string>
#include <vector>

#include "arm/arm_config.hpp"
#include "device/device_messages.hpp"

namespace armd::device {

struct PulseLimits {
    int min_us = 500;
    int max_us = 2500;
};

struct BoardSettings {
    std::array<PulseLimits, channel_count> limits{};
    std::array<int, channel_count> current_ma{};
    int budget_ma = 2250;
    int watchdog_ms = 1000;  // 0 = off; firmware time, so scaled by a simulator's time factor
    int report_ms = 100;     // status report period, 0 = off

    // `$L0=500,2500` ... as the firmware prints them in `$$`, saved settings only.
    std::vector<std::string> saved_lines() const;
};

BoardSettings board_settings_from_arm(const arm::ArmConfig& arm);

}  // namespace armd::device
