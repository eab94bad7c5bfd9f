#include "sim/line_faults.hpp"

namespace armd::sim {

std::string LineFaults::apply(std::string_view bytes) {
    if (garbage_rate_ <= 0.0 && drop_rate_ <= 0.0) return std::string(bytes);
    std::uniform_real_distribution<double> chance(0.0, 1.0);
    std::uniform_int_distribution<int> any_byte(0, 255);
    std::string out;
    out.reserve(bytes.size());
    for (const char c : bytes) {
        if (chance(rng_) < drop_rate_) continue;
        out.push_back(chance(rng_) < garbage_rate_ ? static_cast<char>(any_byte(rng_)) : c);
    }
    return out;
}

}  // namespace armd::sim
