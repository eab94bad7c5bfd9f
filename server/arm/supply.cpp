#include "arm/supply.hpp"

namespace armd::arm {

Supply supply_model(const ArmConfig& arm) {
    Supply supply;
    for (const JointConfig& j : arm.joints) {
        supply.moving_current_a[static_cast<std::size_t>(j.channel)] = j.servo.moving_current_a;
    }
    supply.moving_current_a[static_cast<std::size_t>(arm.gripper.channel)] =
        arm.gripper.servo.moving_current_a;
    supply.budget_a = arm.supply.budget_a;
    return supply;
}

double moving_current_a(const Supply& supply, ChannelSet moving) {
    double total = 0.0;
    for (std::size_t ch = 0; ch < supply.moving_current_a.size(); ++ch) {
        if (moving.test(ch)) total += supply.moving_current_a[ch];
    }
    return total;
}

}  // namespace armd::arm
