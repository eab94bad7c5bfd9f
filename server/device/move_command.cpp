#include "device/move_command.hpp"

namespace armd::device {

std::string move_command(std::span<const arm::ServoTarget> group, std::chrono::milliseconds duration) {
    std::string line;
    for (const arm::ServoTarget& t : group) {
        line += '#' + std::to_string(t.channel) + 'P' + std::to_string(t.pulse_us);
        if (t.speed_us_per_s > 0) line += 'S' + std::to_string(t.speed_us_per_s);
    }
    if (duration.count() > 0) line += 'T' + std::to_string(duration.count());
    return line;
}

}  // namespace armd::device
