#pragma once
// A bad serial line: each byte is lost with one probability and replaced by a random byte with
// another. Applied to both directions.
#include <random>
#include <string>
#include <string_view>

namespace armd::sim {

class LineFaults {
public:
    explicit LineFaults(unsigned seed = 7) : rng_(seed) {}

    void set(double garbage_rate, double drop_rate) {
        garbage_rate_ = garbage_rate;
        drop_rate_ = drop_rate;
    }
    double garbage_rate() const { return garbage_rate_; }
    double drop_rate() const { return drop_rate_; }
    std::string apply(std::string_view bytes);

private:
    std::mt19937 rng_;
    double garbage_rate_ = 0.0;
    double drop_rate_ = 0.0;
};

}  // namespace armd::sim
