#include "device/board_settings.hpp"

#include <cmath>

namespace armd::device {

std::vector<std::string> BoardSettings::saved_lines() const {
    std::vector<std::string> lines;
    for (int ch = 0; ch < channel_count; ++ch) {
        const auto& l = limits[static_cast<std::size_t>(ch)];
        lines.push_back("$L" + std::to_string(ch) + "=" + std::to_string(l.min_us) + "," + std::to_string(l.max_us));
    }
    for (int ch = 0; ch < channel_count; ++ch)
        lines.push_back("$C" + std::to_string(ch) + "=" + std::to_string(current_ma[static_cast<std::size_t>(ch)]));
    lines.push_back("$B=" + std::to_string(budget_ma));
    lines.push_back("$W=" + std::to_string(watchdog_ms));
    return lines;
}

BoardSettings board_settings_from_arm(const arm::ArmConfig& arm) {
    BoardSettings settings;
    const auto set_channel = [&](int ch, double min_us, double max_us, double current_a) {
        auto& l = settings.limits[static_cast<std::size_t>(ch)];
        // Inward rounding: the board must never accept a pulse the server would refuse.
        l.min_us = static_cast<int>(std::ceil(min_us));
        l.max_us = static_cast<int>(std::floor(max_us));
        settings.current_ma[static_cast<std::size_t>(ch)] = static_cast<int>(std::lround(current_a * 1000.0));
    };
    for (const auto& joint : arm.joints)
        set_channel(joint.channel, joint.calibration.min_us, joint.calibration.max_us, joint.servo.moving_current_a);
    const auto& gripper = arm.gripper;
    set_channel(gripper.channel, gripper.calibration.min_us, gripper.calibration.max_us,
                gripper.servo.moving_current_a);
    settings.budget_ma = static_cast<int>(std::lround(arm.supply.budget_a * 1000.0));
    return settings;
}

}  // namespace armd::device
