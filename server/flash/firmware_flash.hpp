#pragma once
// Flashing a BotBoarduino, everything before the board is talked to again: the image checked,
// the port checked, then avrdude at the bootloader's speed. An unknown board is tried at 57,600
// baud (the Duemilanove bootloader the BotBoarduino ships with) and then 115,200 (optiboot,
// as on an Uno); a speed that gets no answer is the only failure that moves on to the next.
#include <array>
#include <boost/asio/awaitable.hpp>
#include <chrono>
#include <optional>
#include <vector>

#include "flash/avrdude.hpp"
#include "flash/firmware_image.hpp"

namespace armd::flash {

constexpr std::array<std::uint32_t, 2> kBootloaderBauds = {57'600, 115'200};

struct FlashRequest {
    std::string port;
    std::filesystem::path hex;
    std::optional<std::uint32_t> baud;  // none: each of kBootloaderBauds in turn
};

struct FlashProgress {
    FlashPhase phase = FlashPhase::connecting;
    int percent = 0;
    std::uint32_t baud = 0;
};

struct FlashReport {
    std::uint32_t baud = 0;                 // the speed the bootloader answered at
    std::chrono::milliseconds duration{0};  // avrdude's run at that speed
    std::size_t bytes = 0;
    std::optional<std::string> version;     // the image's, to be seen in the board's banner
};

// The checks that need no board: the image (firmware_image.hpp's codes) and the port
// (serial_port_access.hpp's). Done again by flash_firmware; exposed so that a caller can refuse
// a request before it releases its own link to the board.
Result<FirmwareImage> check_flash_request(const FlashRequest& request);

// Error codes: the checks' and run_avrdude's; "not_in_sync" names every speed tried.
boost::asio::awaitable<Result<FlashReport>> flash_firmware(FlashRequest request,
                                                           std::function<void(const FlashProgress&)> progress);

}  // namespace armd::flash
