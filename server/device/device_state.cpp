#include "device/device_state.hpp"

#include <algorithm>

namespace armd::device {

std::string_view to_string(LinkState state) {
    switch (state) {
        case LinkState::disconnected: return "disconnected";
        case LinkState::connecting: return "connecting";
        case LinkState::ready: return "ready";
        case LinkState::fault: return "fault";
    }
    return "?";
}

bool DeviceState::any_moving() const { return std::ranges::any_of(moving, [](bool m) { return m; }); }

}  // namespace armd::device
