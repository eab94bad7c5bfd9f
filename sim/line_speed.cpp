#include "sim/line_speed.hpp"

#include <algorithm>
#include <cmath>

namespace armd::sim {
namespace {

constexpr int kFrameBits = 10;  // start, 8 data (LSB first), stop

// The transmitted line, idle high before and after: its level in bit slot `slot` (slot 0 is the
// first byte's start bit).
bool level(std::string_view bytes, std::int64_t slot) {
    if (slot < 0 || slot >= static_cast<std::int64_t>(bytes.size()) * kFrameBits) return true;
    const auto byte = static_cast<std::uint8_t>(bytes[static_cast<std::size_t>(slot / kFrameBits)]);
    const int bit = static_cast<int>(slot % kFrameBits);
    if (bit == 0) return false;
    if (bit == kFrameBits - 1) return true;
    return (byte >> (bit - 1)) & 1;
}

}  // namespace

std::string reframe(std::string_view bytes, std::uint32_t tx_baud, std::uint32_t rx_baud) {
    // Time in transmitted bit slots; one received bit lasts `ratio` of them.
    const double ratio = static_cast<double>(tx_baud) / rx_baud;
    const std::int64_t end = static_cast<std::int64_t>(bytes.size()) * kFrameBits;
    auto at = [&](double t) { return level(bytes, static_cast<std::int64_t>(std::floor(t))); };
    std::string out;
    double t = 0.0;
    std::int64_t slot = 0;
    while (true) {
        // The receiver waits for a falling edge, which can only come at a slot boundary.
        slot = std::max(slot, static_cast<std::int64_t>(std::ceil(t)));
        while (slot < end && !(level(bytes, slot - 1) && !level(bytes, slot))) ++slot;
        if (slot >= end) break;
        const double start = static_cast<double>(slot);
        t = start + 0.5 * ratio;
        if (at(t)) continue;  // a glitch, not a start bit
        std::uint8_t byte = 0;
        for (int bit = 0; bit < 8; ++bit) {
            if (at(start + (1.5 + bit) * ratio)) byte |= static_cast<std::uint8_t>(1 << bit);
        }
        // A low stop bit is a framing error; the UART still hands the byte over.
        t = start + 9.5 * ratio;
        out.push_back(static_cast<char>(byte));
    }
    return out;
}

std::string across_line(std::string_view bytes, std::uint32_t tx_baud, std::optional<std::uint32_t> rx_baud) {
    if (!rx_baud || std::abs(static_cast<double>(tx_baud) / *rx_baud - 1.0) < 0.005) return std::string(bytes);
    return reframe(bytes, tx_baud, *rx_baud);
}

void PacedLine::push(std::string_view bytes, std::uint64_t now_us) {
    if (bytes.empty()) return;
    // An idle line starts the first byte now; a busy one queues it behind the rest.
    if (pending_.empty()) next_due_us_ = std::max(next_due_us_, static_cast<double>(now_us)) + frame_us_;
    pending_.append(bytes);
}

std::string PacedLine::arrived(std::uint64_t now_us) {
    if (pending_.empty() || next_due_us_ > static_cast<double>(now_us)) return {};
    const auto due = static_cast<std::size_t>((static_cast<double>(now_us) - next_due_us_) / frame_us_) + 1;
    const auto n = std::min(due, pending_.size());
    std::string out = pending_.substr(0, n);
    pending_.erase(0, n);
    next_due_us_ += static_cast<double>(n) * frame_us_;
    if (pending_.empty()) next_due_us_ -= frame_us_;  // the line is free from the last stop bit on
    return out;
}

}  // namespace armd::sim
