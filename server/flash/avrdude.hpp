#pragma once
// One run of avrdude (Debian's package) against an Arduino bootloader: `-c arduino`, STK500v1
// over the serial port, the flash written page by page without a chip erase (-D, as the
// bootloader cannot erase itself) and read back to verify. Its progress bars become progress
// events; its messages, when it fails, become one error with a stable code.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "common/result.hpp"

namespace armd::flash {

struct AvrdudeRequest {
    std::string port;
    std::uint32_t baud = 57'600;
    std::filesystem::path hex;
    // Each attempt to sync waits avrdude's 5 s receive time-out when nothing answers.
    int sync_attempts = 2;
    std::chrono::seconds time_limit{120};
};

enum class FlashPhase { connecting, writing, verifying };
const char* to_string(FlashPhase phase);

struct AvrdudeProgress {
    FlashPhase phase = FlashPhase::connecting;
    int percent = 0;  // of this phase
};

using ProgressFn = std::function<void(const AvrdudeProgress&)>;

// Error codes: "avrdude_missing"; "not_in_sync" (no bootloader answered at this speed);
// "open_failed"; "wrong_mcu" (the signature is not an ATmega328P's); "verify_failed";
// "flash_interrupted" (the port went away mid-write); "flash_timeout"; "flash_failed".
boost::asio::awaitable<Status> run_avrdude(AvrdudeRequest request, ProgressFn progress);

// What went wrong, read off avrdude's messages: exposed for its tests.
Error classify_avrdude_failure(const std::string& output, const AvrdudeRequest& request);

}  // namespace armd::flash
