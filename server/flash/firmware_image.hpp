#pragma once
// A firmware image for the BotBoarduino, read from Intel HEX and checked before anything touches
// the board: every record well formed with a good checksum, an end record, an image for an
// ATmega328P (its first 26 words pairs are the interrupt vectors, each a JMP) that fits below
// the 2 KB bootloader (30,720 bytes). armd's own images carry their version in the banner
// string ("ARMFW 1.0.0 proto ..."), which is how a flash is checked afterwards.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.hpp"

namespace armd::flash {

// Room for the program on a 32 KB ATmega328P whose top 2 KB hold the bootloader (Arduino's
// boards.txt for the Duemilanove/BotBoarduino: maximum size 30,720).
constexpr std::size_t kApplicationBytes = 30'720;

struct FirmwareImage {
    std::vector<std::uint8_t> bytes;      // from address 0, gaps as 0xFF (erased flash)
    std::optional<std::string> version;   // the armd firmware's version, if it is one
};

// Error codes: "bad_hex" (with the line), "too_large", "wrong_mcu".
Result<FirmwareImage> parse_firmware_image(std::string_view intel_hex);
// As above, and "no_image" when the file cannot be read.
Result<FirmwareImage> read_firmware_image(const std::filesystem::path& path);

}  // namespace armd::flash
