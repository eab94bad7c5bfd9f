#pragma once
// The latest IR samples, oldest first, with what the host made of them.
#include <chrono>
#include <cstdint>
#include <vector>

#include "sensor/ir_curve.hpp"

namespace armd::device {

struct IrSample {
    std::chrono::steady_clock::time_point received;
    std::uint32_t board_time_ms = 0;
    std::uint16_t raw = 0;
    double volts = 0.0;
    double step_volts = 0.0;  // one count of the board's converter: 10 bits on armd's, 8 on an SSC-32U
    sensor::DistanceReading distance{};
};

class IrRing {
public:
    explicit IrRing(std::size_t capacity = 256) : samples_(capacity) {}

    void push(const IrSample& sample);
    std::size_t size() const { return count_ < samples_.size() ? count_ : samples_.size(); }
    std::size_t capacity() const { return samples_.size(); }
    std::uint64_t total() const { return count_; }
    // The last n samples (at most size()), oldest first.
    std::vector<IrSample> latest(std::size_t n) const;

private:
    std::vector<IrSample> samples_;
    std::uint64_t count_ = 0;
};

}  // namespace armd::device
