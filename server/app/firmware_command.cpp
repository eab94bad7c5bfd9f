// armd firmware flash: the board's firmware through its bootloader with avrdude, then the board
// checked on a fresh link: it must start the image and report its version.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/io_context.hpp>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "app/app_config.hpp"
#include "app/cli_args.hpp"
#include "app/serve_options.hpp"
#include "app/subcommands.hpp"
#include "device/serial_ports.hpp"
#include "flash/board_check.hpp"
#include "flash/firmware_flash.hpp"

namespace armd::app {

namespace {

namespace asio = boost::asio;
using namespace std::chrono_literals;

const char* const kUsage =
    "usage: armd firmware flash [--device PORT] [--hex FILE] [--baud 57600|115200] [--config FILE]\n"
    "  writes the image (default: the firmware that ships with this armd) through the board's\n"
    "  bootloader with avrdude, then waits for the board to start it and checks its version.\n"
    "  --device  the board's serial port; default: the one USB serial port there is\n"
    "  --baud    the bootloader's speed; default: 57600 (BotBoarduino), then 115200 (optiboot)\n"
    "  --config  the arm config, for the link's settings (default: the shipped al5d.json)\n"
    "  Stop armd serve first, or flash from its page: the port must be free.\n";

constexpr OptionSpec kOptions[] = {{"--device", 1}, {"--hex", 1}, {"--baud", 1}, {"--config", 1}, {"--help", 0}};

Result<flash::FlashRequest> flash_request(const ParsedArgs& args) {
    flash::FlashRequest request;
    request.hex = args.has("--hex") ? std::filesystem::path(args.value("--hex")) : shipped_firmware_image();
    if (request.hex.empty()) {
        return make_error("no_image", "this armd was built without its firmware (-DARMD_FIRMWARE=OFF): give --hex");
    }
    if (args.has("--baud")) {
        const auto baud = args.value("--baud");
        if (baud != "57600" && baud != "115200") return make_error("usage", "--baud must be 57600 or 115200");
        request.baud = static_cast<std::uint32_t>(std::stoul(std::string(baud)));
    }
    if (args.has("--device")) {
        request.port = std::string(args.value("--device"));
    } else {
        auto port = device::only_usb_port();
        if (!port) return port.error();
        request.port = *port;
    }
    return request;
}

// One line per phase and every 25 %, or a line redrawn in place on a terminal.
class ProgressPrinter {
public:
    void operator()(const flash::FlashProgress& p) {
        const bool tty = ::isatty(STDERR_FILENO) != 0;
        if (!tty && p.phase == last_phase_ && p.percent / 25 == last_percent_ / 25) return;
        last_phase_ = p.phase;
        last_percent_ = p.percent;
        std::fprintf(stderr, "%s%-10s %3d %%  at %u baud%s", tty ? "\r" : "", flash::to_string(p.phase), p.percent,
                     p.baud, tty ? "" : "\n");
        if (tty && p.percent == 100) std::fputc('\n', stderr);
    }

private:
    flash::FlashPhase last_phase_ = flash::FlashPhase::connecting;
    int last_percent_ = -1;
};

asio::awaitable<int> flash_and_check(flash::FlashRequest request, std::filesystem::path config_file) {
    auto config = load_app_config(config_file);
    if (!config) {
        std::cerr << "armd firmware: " << config.error().message << '\n';
        co_return 1;
    }
    const auto report = co_await flash::flash_firmware(request, ProgressPrinter{});
    if (!report) {
        std::cerr << "armd firmware: " << report.error().code << ": " << report.error().message << '\n';
        co_return 1;
    }
    std::printf("flashed %zu bytes at %u baud in %.1f s\n", report->bytes, report->baud,
                static_cast<double>(report->duration.count()) / 1000.0);
    if (!report->version) {
        std::printf("the image is not armd's firmware: its start is not checked\n");
        co_return 0;
    }
    device::DeviceOptions options;
    options.url = request.port;
    options.settings = device::board_settings_from_arm(config->arm);
    device::Device device(co_await asio::this_coro::executor, options, config->arm, config->sensor);
    device.start();
    const auto version = co_await flash::check_flashed_board(device, report->version, 10s);
    device.stop();
    if (!version) {
        std::cerr << "armd firmware: " << version.error().code << ": " << version.error().message << '\n';
        co_return 1;
    }
    std::printf("the board runs armd firmware %s\n", version->c_str());
    co_return 0;
}

}  // namespace

int run_firmware(Args args) {
    if (args.empty() || args[0] != "flash") {
        std::cerr << kUsage;
        return 2;
    }
    const auto parsed = parse_args(args.subspan(1), kOptions);
    if (!parsed || parsed->has("--help")) {
        if (!parsed) std::cerr << "armd firmware: " << parsed.error().message << "\n\n";
        (parsed ? std::cout : std::cerr) << kUsage;
        return parsed ? 0 : 2;
    }
    auto request = flash_request(*parsed);
    if (!request) {
        std::cerr << "armd firmware: " << request.error().message << '\n';
        return request.error().code == "usage" ? 2 : 1;
    }
    const std::filesystem::path config = parsed->has("--config") ? std::filesystem::path(parsed->value("--config"))
                                                                 : shipped_arm_config();
    asio::io_context io;
    int status = 1;
    asio::co_spawn(io, flash_and_check(std::move(*request), config), [&](std::exception_ptr e, int code) {
        if (e) std::rethrow_exception(e);
        status = code;
    });
    io.run();
    return status;
}

}  // namespace armd::app
