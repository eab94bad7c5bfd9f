// Flashing for real: Debian's avrdude writes armfw.hex through the Arduino bootloader Debian
// ships (ATmegaBOOT_168_atmega328.hex, the Duemilanove/BotBoarduino one), which runs in simavr
// behind the simulator's pty; the board then starts the image and armd reads its banner.
#include <chrono>
#include <fstream>
#include <iostream>

#include "../device/link_rig.hpp"
#include "flash/board_check.hpp"
#include "flash/firmware_flash.hpp"
#include "intel_hex_writer.hpp"

namespace armd::flash {
namespace {

using device::testing::LinkRig;
using namespace std::chrono_literals;
namespace asio = boost::asio;

// A BotBoarduino as it might come: the bootloader, and nothing (or armd's firmware) in flash.
sim::SimOptions board(bool with_firmware = false) {
    sim::SimOptions o;
    o.bootloader_hex = ARDUINO_BOOTLOADER_HEX;
    if (with_firmware) o.firmware_elf = ARMFW_ELF;
    return o;
}

FlashRequest request_for(const LinkRig& rig, std::optional<std::uint32_t> baud = std::nullopt) {
    return {.port = rig.link_path.string(), .hex = ARMFW_HEX, .baud = baud};
}

struct ProgressLog {
    std::vector<FlashProgress> seen;
    int highest(FlashPhase phase) const {
        int best = -1;
        for (const auto& p : seen) {
            if (p.phase == phase) best = std::max(best, p.percent);
        }
        return best;
    }
};

TEST(FlashSim, ABlankBoardIsFlashedThroughItsBootloaderAndStartsTheImage) {
    LinkRig rig("empty-area", board());
    rig.run([&]() -> asio::awaitable<void> {
        ProgressLog log;
        std::function<void(const FlashProgress&)> progress = [&log](const FlashProgress& p) { log.seen.push_back(p); };
        const auto started = std::chrono::steady_clock::now();
        const auto report = co_await flash_firmware(request_for(rig), progress);
        CO_ASSERT_TRUE(report.ok(), report.error().code << ": " << report.error().message);
        const auto flashed = std::chrono::steady_clock::now();
        EXPECT_EQ(report->baud, 57600u) << std::string_view("the Duemilanove bootloader's speed, tried first");
        EXPECT_EQ(report->version, std::optional<std::string>("1.0.0"));
        EXPECT_EQ(log.highest(FlashPhase::writing), 100);
        EXPECT_EQ(log.highest(FlashPhase::verifying), 100);
        rig.device.start();
        const auto version = co_await check_flashed_board(rig.device, report->version, 10s);
        CO_ASSERT_TRUE(version.ok(), version.error().message);
        EXPECT_EQ(*version, "1.0.0");
        const auto ms = [](auto d) { return std::chrono::duration_cast<std::chrono::milliseconds>(d).count(); };
        std::cout << "flash of " << report->bytes << " bytes: " << ms(flashed - started) << " ms (avrdude "
                  << report->duration.count() << " ms), banner " << ms(std::chrono::steady_clock::now() - flashed)
                  << " ms later\n";
    }, 90s);
}

// The cable pulled while pages are being written: avrdude fails, the flash below the bootloader
// is half old and half new, and the bootloader, which nothing writes, still answers the next
// flash after the board is plugged back in.
TEST(FlashSim, ALinkCutMidFlashLeavesTheBootloaderAndTheNextFlashSucceeds) {
    LinkRig rig("empty-area", board());
    rig.run([&]() -> asio::awaitable<void> {
        bool cut = false;
        std::function<void(const FlashProgress&)> cut_midway = [&](const FlashProgress& p) {
            if (cut || p.phase != FlashPhase::writing || p.percent < 30) return;
            cut = true;
            rig.sim.call([](sim::Simulator& s) {
                s.set_unplugged(true);
                return 0;
            });
        };
        const auto interrupted = co_await flash_firmware(request_for(rig), cut_midway);
        CO_ASSERT_TRUE(!interrupted.ok());
        EXPECT_TRUE(cut);
        EXPECT_EQ(interrupted.error().code, "flash_interrupted") << interrupted.error().message;
        rig.sim.call([](sim::Simulator& s) {
            s.set_unplugged(false);
            return 0;
        });
        const auto report = co_await flash_firmware(request_for(rig), {});
        CO_ASSERT_TRUE(report.ok(), report.error().code << ": " << report.error().message);
        rig.device.start();
        const auto version = co_await check_flashed_board(rig.device, report->version, 10s);
        CO_ASSERT_TRUE(version.ok(), version.error().message);
        EXPECT_EQ(*version, "1.0.0");
    }, 120s);
}

// The pty carries the speed avrdude set: at 115,200 the 57,600-baud bootloader reads garbage and
// sends it back, as a real port would.
TEST(FlashSim, AWrongSpeedGetsNoAnswerAndTheErrorSaysWhichWasTried) {
    LinkRig rig("empty-area", board(true));
    rig.run([&]() -> asio::awaitable<void> {
        const auto report = co_await flash_firmware(request_for(rig, 115200), {});
        CO_ASSERT_TRUE(!report.ok());
        EXPECT_EQ(report.error().code, "not_in_sync");
        EXPECT_NE(report.error().message.find("at 115200 baud"), std::string::npos) << report.error().message;
        // Nothing was written: the board still starts its old firmware.
        rig.device.start();
        const auto version = co_await check_flashed_board(rig.device, std::string("1.0.0"), 10s);
        EXPECT_TRUE(version.ok()) << (version.ok() ? "" : version.error().message);
    }, 90s);
}

// armd's firmware on a board with no bootloader (the simulator's core board) answers no STK500
// at either speed.
TEST(FlashSim, ABoardWithoutABootloaderIsNotInSyncAtEitherSpeed) {
    LinkRig rig("empty-area", sim::SimOptions{});
    rig.run([&]() -> asio::awaitable<void> {
        std::vector<std::uint32_t> tried;
        std::function<void(const FlashProgress&)> note = [&tried](const FlashProgress& p) {
            if (tried.empty() || tried.back() != p.baud) tried.push_back(p.baud);
        };
        const auto report = co_await flash_firmware(request_for(rig), note);
        CO_ASSERT_TRUE(!report.ok());
        EXPECT_EQ(report.error().code, "not_in_sync");
        EXPECT_EQ(tried, (std::vector<std::uint32_t>{57600, 115200}));
        EXPECT_NE(report.error().message.find("at 57600 and 115200 baud"), std::string::npos) << report.error().message;
    }, 90s);
}

TEST(FlashSim, AnImageTooLargeIsRefusedBeforeAvrdudeRuns) {
    LinkRig rig("empty-area", board(true));
    const auto path = std::filesystem::temp_directory_path() / ("armd-too-large-" + std::to_string(::getpid()) + ".hex");
    std::ofstream(path) << testing::intel_hex(testing::avr_program(kApplicationBytes + 100));
    rig.run([&]() -> asio::awaitable<void> {
        FlashRequest request = request_for(rig);
        request.hex = path;
        bool ran = false;
        std::function<void(const FlashProgress&)> note = [&ran](const FlashProgress&) { ran = true; };
        const auto report = co_await flash_firmware(request, note);
        CO_ASSERT_TRUE(!report.ok());
        EXPECT_EQ(report.error().code, "too_large");
        EXPECT_FALSE(ran);
    });
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace armd::flash
