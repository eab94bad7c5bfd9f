#pragma once
// Two ends of a serial line at different speeds: what the receiver's UART makes of the
// transmitter's frames (8N1), bit by bit. Within a few per cent the bytes come through (the
// receiver samples each bit near its middle); further off they turn into other bytes, bytes
// are lost or split, as on a real port opened at the wrong baud.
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

}  // namespace armd::sim
