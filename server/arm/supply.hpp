#pragma once
// The servo supply: what each servo draws while moving against what the adapter delivers. The
// paper's six servos draw 2265 mA together against a 2250 mA adapter, so not all may move at once.
#include <array>
#include <bitset>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"

namespace armd::arm {

// Moving servos by board channel (docs/protocol.md).
using ChannelSet = std::bitset<kChannelCount>;

struct Supply {
    std::array<double, kChannelCount> moving_current_a{};   // by channel
    double budget_a = 0.0;
};

Supply supply_model(const ArmConfig& arm);

double moving_current_a(const Supply& supply, ChannelSet moving);

inline bool within_budget(const Supply& supply, ChannelSet moving) {
    return moving_current_a(supply, moving) <= supply.budget_a;
}

}  // namespace armd::arm
