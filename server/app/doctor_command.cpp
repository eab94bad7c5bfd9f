// armd doctor: the board's checks before a sort, one line each, ✓ or ✗ with what to do.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/io_context.hpp>
#include <iostream>

#include "app/app_config.hpp"
#include "app/cli_args.hpp"
#include "app/serve_options.hpp"
#include "app/subcommands.hpp"
#include "device/board_url.hpp"
#include "device/serial_ports.hpp"
#include "doctor/board_checks.hpp"
#include "flash/firmware_image.hpp"

namespace armd::app {

namespace {

namespace asio = boost::asio;

const char* const kUsage =
    "usage: armd doctor [--device URL] [--config FILE]\n"
    "  checks the board armd would drive: the port, the firmware and its version, the reset\n"
    "  cause, the settings in EEPROM, the servos, the IR sensor and the servos' calibration in the\n"
    "  config. Nothing moves.\n"
    "  --device  the board: its serial port (or pty, tcp://host:port), ssc32u:PORT[?baud=N] for an\n"
    "            SSC-32U (docs/device.md); default: the one USB serial port, armd's firmware\n"
    "  --config  the arm config the settings are compared with (default: the shipped al5d.json)\n"
    "  Exits 0 when every check passes, 1 otherwise. With armd serve running, GET /api/doctor.\n";

constexpr OptionSpec kOptions[] = {{"--device", 1}, {"--config", 1}, {"--help", 0}};

void print(const doctor::Check& check) {
    std::cout << (check.ok ? "\u2713 " : "\u2717 ") << check.name << ": " << check.found << '\n';
    if (!check.ok) std::cout << "    \u2192 " << check.fix << '\n';
}

asio::awaitable<int> run_checks(std::string url, AppConfig config) {
    const auto board = device::parse_board_url(url);
    if (!board) {
        std::cerr << "armd doctor: " << board.error().message << '\n';
        co_return 2;
    }
    // A tcp:// bridge has no port here to check.
    if (!board->transport.starts_with("tcp://")) {
        const auto checked = doctor::check_port(board->transport);
        print(checked);
        if (!checked.ok) co_return 1;
    }
    doctor::Expectations expected;
    if (const auto image = flash::read_firmware_image(shipped_firmware_image()); image) expected.firmware_version = image->version;
    expected.settings = device::board_settings_from_arm(config.arm);
    device::DeviceOptions options;
    options.url = url;
    options.settings = expected.settings;
    device::Device device(co_await asio::this_coro::executor, options, config.arm, config.sensor);
    device.start();
    auto checks = co_await doctor::check_board(device, expected);
    device.stop();
    checks.push_back(doctor::check_calibration(doctor::calibration_state(config.servo_calibration, config.sensor_calibration)));
    for (const auto& check : checks) print(check);
    co_return std::ranges::all_of(checks, &doctor::Check::ok) ? 0 : 1;
}

}  // namespace

int run_doctor(Args args) {
    const auto parsed = parse_args(args, kOptions);
    if (!parsed || parsed->has("--help")) {
        if (!parsed) std::cerr << "armd doctor: " << parsed.error().message << "\n\n";
        (parsed ? std::cout : std::cerr) << kUsage;
        return parsed ? 0 : 2;
    }
    auto port = parsed->has("--device") ? Result<std::string>(std::string(parsed->value("--device"))) : device::only_usb_port();
    if (!port) {
        std::cerr << "armd doctor: " << port.error().message << '\n';
        return port.error().code == "usage" ? 2 : 1;
    }
    const std::filesystem::path config_file = parsed->has("--config") ? std::filesystem::path(parsed->value("--config"))
                                                                      : shipped_arm_config();
    auto config = load_app_config(config_file);
    if (!config) {
        std::cerr << "armd doctor: " << config.error().message << '\n';
        return 2;
    }
    asio::io_context io;
    int status = 1;
    asio::co_spawn(io, run_checks(*port, std::move(*config)), [&](std::exception_ptr e, int code) {
        if (e) std::rethrow_exception(e);
        status = code;
    });
    io.run();
    return status;
}

}  // namespace armd::app
