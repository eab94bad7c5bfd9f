#pragma once
// Two ends of a serial line at different speeds: what the receiver's UART makes of the
// transmitter's frames (8N1), bit by bit. Within a few per cent the bytes come through (the
// receiver samples each bit near its middle); further off they turn into other bytes, bytes
// are lost or split, as on a real port opened at the wrong baud.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace armd::sim {

// The receiver's bytes for `bytes` sent back to back at tx_baud and read at rx_baud.
std::string reframe(std::string_view bytes, std::uint32_t tx_baud, std::uint32_t rx_baud);

// The bytes as they arrive: unchanged when the speeds agree to within 0.5 % (no bit can slip in
// a frame), reframed otherwise; unknown speed (a TCP client) means no line to mismatch.
std::string across_line(std::string_view bytes, std::uint32_t tx_baud, std::optional<std::uint32_t> rx_baud);

// One direction of the line in time: bytes handed to it leave one after another, each a frame's
// time (10 bits at the baud) after the one before, so a 40-byte group line at 9600 baud reaches
// the board 41.7 ms after it was written, as on a real UART. Times in simulated microseconds.
class PacedLine {
public:
    void set_baud(std::uint32_t baud) { frame_us_ = 10e6 / baud; }
    void push(std::string_view bytes, std::uint64_t now_us);
    // The bytes whose last bit has arrived by now_us, in order.
    std::string arrived(std::uint64_t now_us);
    bool empty() const { return pending_.empty(); }

private:
    std::string pending_;
    double next_due_us_ = 0;  // when the first pending byte's stop bit ends
    double frame_us_ = 10e6 / 115'200;
};

}  // namespace armd::sim
