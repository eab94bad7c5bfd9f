#pragma once
// Which board a device URL names, in the one place the kind is chosen: `armd serve --device`,
// the page's connection panel and POST /api/connection all take the same string (docs/device.md).
//   /dev/ttyUSB0, /dev/pts/7, tcp://host:port        armd's firmware (BotBoarduino), 115200 baud
//   ssc32u:/dev/ttyUSB0[?baud=9600][&ir=B]           Lynxmotion's SSC-32U, its stock firmware
// Without `baud` armd tries the SSC-32U's three rates in turn and says which answered.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.hpp"

namespace armd::device {

enum class BoardKind { botboarduino, ssc32u };

std::string_view to_string(BoardKind kind);

// armd's firmware runs its UART at one rate (docs/protocol.md).
inline constexpr std::uint32_t kFirmwareBaud = 115200;
// The rates an SSC-32U's button selects (its user guide), its default first.
inline constexpr std::array<std::uint32_t, 3> kSsc32uBauds{9600, 38400, 115200};
// The analog input the Sharp sensor is wired to unless the URL names another: the first.
inline constexpr char kSsc32uDefaultIrInput = 'A';
// How many of armd's firmware's 10-bit IR counts one of the board's counts spans: an SSC-32U's
// input has 8 bits, so a quiet live sensor's ripple leaves it on one count that many times as long.
constexpr int ir_count_span(BoardKind kind) { return kind == BoardKind::ssc32u ? 4 : 1; }

struct BoardUrl {
    BoardKind kind = BoardKind::botboarduino;
    std::string transport;              // what open_transport takes
    std::optional<std::uint32_t> baud;  // SSC-32U only; none: detect
    char ir_input = kSsc32uDefaultIrInput;
};

// Error code "bad_url", the message naming the part at fault and what is allowed.
Result<BoardUrl> parse_board_url(std::string_view url);

}  // namespace armd::device
