#include "motion/group_timing.hpp"

#include <algorithm>
#include <cstdlib>

namespace armd::motion {

int ramp_ms(int distance_us, int speed_us_per_s) {
    const long long scaled = 1000LL * std::abs(distance_us);
    return static_cast<int>((scaled + speed_us_per_s - 1) / speed_us_per_s);
}

int group_ms(int longest_ramp_ms) {
    const int frames = (longest_ramp_ms + kServoFrameMs - 1) / kServoFrameMs;
    return std::max(frames, 1) * kServoFrameMs;
}

}  // namespace armd::motion
