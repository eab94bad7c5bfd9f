#include "sorting/carried_fate.hpp"

#include <array>
#include <cmath>

#include "common/units.hpp"

namespace armd::sorting {
namespace {

// Servo deadband and pulse rounding stay well inside this; any jog moves a joint further.
constexpr double kSameJoint_rad = 0.5 * kDeg;
constexpr double kOpenSlack_m = 0.001;

enum class Jaws { limp, open, closed };

Jaws jaws(const device::DeviceState& board, double open_width_m) {
    if (!board.gripper_width_m) return Jaws::limp;
    return *board.gripper_width_m >= open_width_m - kOpenSlack_m ? Jaws::open : Jaws::closed;
}

bool at_release_point(const store::CarriedObject& carried, const device::DeviceState& board) {
    for (std::size_t i = 0; i < carried.release_joints_rad.size(); ++i) {
        const auto& q = board.joint_rad[i];
        if (!q || std::abs(*q - carried.release_joints_rad[i]) > kSameJoint_rad) return false;
    }
    return true;
}

}  // namespace

std::string_view to_string(CarriedFate fate) {
    static constexpr std::array<std::string_view, 6> names{"forget", "lost", "put_back", "place", "release_here", "moved"};
    return names[static_cast<std::size_t>(fate)];
}

CarriedFate carried_fate(const store::CarriedObject& carried, const device::DeviceState& board, double open_width_m) {
    const Jaws now = jaws(board, open_width_m);
    switch (carried.phase) {
        case store::CarryPhase::picked:
            // Open: the grasp never closed. Limp: it fell back where it was being picked up.
            return now == Jaws::closed ? CarriedFate::put_back : CarriedFate::forget;
        case store::CarryPhase::carrying:
            return now == Jaws::closed ? CarriedFate::place : CarriedFate::lost;
        case store::CarryPhase::releasing:
            if (now != Jaws::closed) return CarriedFate::forget;
            return at_release_point(carried, board) ? CarriedFate::release_here : CarriedFate::moved;
    }
    return CarriedFate::moved;
}

}  // namespace armd::sorting
