#include "motion/wire_command.hpp"

namespace armd::motion {

std::string wire_command(const MotionStep& step) {
    std::string line;
    for (const ChannelTarget& t : step.targets) {
        line += '#' + std::to_string(t.channel) + 'P' + std::to_string(t.pulse_us);
        if (t.speed_us_per_s > 0) line += 'S' + std::to_string(t.speed_us_per_s);
    }
    if (step.duration_ms > 0) line += 'T' + std::to_string(step.duration_ms);
    return line;
}

}  // namespace armd::motion
