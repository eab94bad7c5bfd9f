#pragma once
// `armd serve`'s command line.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/subcommands.hpp"
#include "common/log.hpp"
#include "common/result.hpp"
#include "device/board_url.hpp"
#include "mqtt/mqtt_config.hpp"

namespace armd::app {

struct ServeOptions {
    std::string address = "127.0.0.1";
    std::uint16_t port = 8080;
    std::optional<std::string> device_url;
    bool sim = false;
    // Which board the simulator is: armd's firmware on a BotBoarduino, or a stock SSC-32U.
    device::BoardKind sim_board = device::BoardKind::botboarduino;
    bool sim_board_given = false;
    std::filesystem::path scenario;  // the simulator's; empty: the shipped default
    // The simulated arm as built (sim/unit.hpp), at most one of the two; neither: the config's.
    std::optional<std::filesystem::path> unit_file;
    std::optional<unsigned> unit_seed;
    double time_factor = 1.0;
    std::filesystem::path db;
    std::filesystem::path web_root;  // empty: no static files
    std::filesystem::path config;
    std::filesystem::path token_file;
    bool public_reads = false;
    std::vector<std::string> allowed_origins;
    std::vector<std::string> allowed_hosts;  // --allow-host, besides the machine's own names
    std::filesystem::path tls_cert;  // both set: HTTPS (and wss:) only; both empty: plain HTTP
    std::filesystem::path tls_key;
    // The firmware image the page and the API flash; empty when this build ships none.
    std::filesystem::path firmware_hex;
    log::Level log_level = log::Level::info;
    // Over the config file's `mqtt` section; a broker from either turns publishing on.
    mqtt::MqttFlags mqtt;
    bool help = false;
};

extern const char* const kServeUsage;

// Error code "usage" with a message naming the flag.
Result<ServeOptions> parse_serve_options(Args args);
// `armd token`'s: only --db, --token-file, --listen and the TLS pair (and --help), with serve's
// defaults.
Result<ServeOptions> parse_token_options(Args args);
// The arm config that ships with armd, installed or in the checkout.
std::filesystem::path shipped_arm_config();
// armd's own firmware image: installed beside the program, or in the build tree; empty when
// this build has none (configured with -DARMD_FIRMWARE=OFF).
std::filesystem::path shipped_firmware_image();

}  // namespace armd::app
