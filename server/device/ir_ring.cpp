#include "device/ir_ring.hpp"

#include <algorithm>

namespace armd::device {

void IrRing::push(const IrSample& sample) {
    samples_[count_ % samples_.size()] = sample;
    ++count_;
}

std::vector<IrSample> IrRing::latest(std::size_t n) const {
    n = std::min(n, size());
    std::vector<IrSample> out;
    out.reserve(n);
    for (std::uint64_t i = count_ - n; i < count_; ++i) out.push_back(samples_[i % samples_.size()]);
    return out;
}

}  // namespace armd::device
