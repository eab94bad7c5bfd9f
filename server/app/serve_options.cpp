#include "app/serve_options.hpp"

#include <charconv>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>

#include "app/cli_args.hpp"
#include "common/resource_path.hpp"

namespace armd::app {

const char* const kServeUsage =
    "usage: armd serve [options]\n"
    "  --listen HOST:PORT     where to serve HTTP (default 127.0.0.1:8080)\n"
    "  --device URL           the board: serial port, pty or tcp://host:port for armd's firmware;\n"
    "                         ssc32u:PORT[?baud=N][&ir=A..H] for a stock SSC-32U (docs/device.md)\n"
    "  --sim                  start the simulated arm in-process and connect to it\n"
    "  --sim-board KIND       the simulated board: botboarduino (default) or ssc32u\n"
    "  --scenario FILE        the simulator's scenario (default config/scenarios/default.json)\n"
    "  --time-factor N        simulated seconds per wall second (default 1)\n"
    "  --unit FILE            the simulated arm as built: its servos' and sensor's variation\n"
    "  --unit-seed N          the same, drawn from a seed (docs/simulator.md \"Units\")\n"
    "  --db PATH              the history database (default $XDG_STATE_HOME/armd/armd.db or ./armd.db)\n"
    "  --web-root DIR         the page's files (default the repository's web/dist when built)\n"
    "  --config FILE          the arm config (default config/al5d.json)\n"
    "  --token-file PATH      the API token (default <db>.token; created 0600 on first start)\n"
    "  --public-reads         reads need no token\n"
    "  --allow-origin ORIGIN  another Origin allowed to send commands (repeatable)\n"
    "  --allow-host NAME      another name the server answers to (repeatable; IP addresses,\n"
    "                         localhost and this machine's name need none)\n"
    "  --tls-cert FILE        serve HTTPS and wss: with this certificate chain (PEM); plain\n"
    "                         HTTP is then redirected (GET, HEAD) or refused. Needs --tls-key\n"
    "  --tls-key FILE         the certificate's private key (PEM, unencrypted; keep it 0600)\n"
    "  --log-level LEVEL      debug, info, warn or error (default info)\n"
    "  --mqtt URL             publish this cell to a broker: mqtt://host[:port] or mqtts://...\n"
    "                         (docs/fleet.md; also the config file's \"mqtt\" section)\n"
    "  --mqtt-ca FILE         mqtts: the broker's CA certificate (default the system's CAs)\n"
    "  --mqtt-user NAME       the broker's username\n"
    "  --mqtt-password-file F the broker's password, read from a file (never on the command line)\n"
    "  --mqtt-client-id ID    the MQTT client id (default armd-<cell>)\n"
    "  --cell NAME            this cell's name in the topics (default the host name)\n"
    "  --mqtt-prefix PREFIX   the topics' prefix (default armd)\n";

namespace {

using Setter = std::function<Status(ServeOptions&, std::string_view)>;

Status listen(ServeOptions& o, std::string_view value) {
    const auto colon = value.rfind(':');
    if (colon == std::string_view::npos || colon == 0) return make_error("usage", "--listen: expected HOST:PORT");
    const auto port_text = value.substr(colon + 1);
    unsigned port = 0;
    const auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
    if (ec != std::errc{} || end != port_text.data() + port_text.size() || port > 65535)
        return make_error("usage", "--listen: '" + std::string(port_text) + "' is not a port");
    o.address = std::string(value.substr(0, colon));
    o.port = static_cast<std::uint16_t>(port);
    return Ok{};
}

Status time_factor(ServeOptions& o, std::string_view value) {
    const auto factor = parse_number(value, "--time-factor");
    if (!factor) return factor.error();
    if (*factor <= 0 || *factor > 1000) return make_error("usage", "--time-factor must be in (0, 1000]");
    o.time_factor = *factor;
    return Ok{};
}

Status log_level(ServeOptions& o, std::string_view value) {
    static const std::map<std::string_view, log::Level> kLevels = {
        {"debug", log::Level::debug}, {"info", log::Level::info}, {"warn", log::Level::warn}, {"error", log::Level::error}};
    const auto it = kLevels.find(value);
    if (it == kLevels.end()) return make_error("usage", "--log-level must be debug, info, warn or error");
    o.log_level = it->second;
    return Ok{};
}

Status unit_seed(ServeOptions& o, std::string_view value) {
    unsigned seed = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seed);
    if (ec != std::errc{} || end != value.data() + value.size())
        return make_error("usage", "--unit-seed: '" + std::string(value) + "' is not a whole number");
    o.unit_seed = seed;
    return Ok{};
}

Status device_url(ServeOptions& o, std::string_view value) {
    if (auto board = device::parse_board_url(value); !board) return make_error("usage", "--device: " + board.error().message);
    o.device_url = std::string(value);
    return Ok{};
}

Status sim_board(ServeOptions& o, std::string_view value) {
    if (value == "botboarduino") o.sim_board = device::BoardKind::botboarduino;
    else if (value == "ssc32u") o.sim_board = device::BoardKind::ssc32u;
    else return make_error("usage", "--sim-board must be botboarduino or ssc32u, not '" + std::string(value) + "'");
    o.sim_board_given = true;
    return Ok{};
}

Setter path(std::filesystem::path ServeOptions::*member) {
    return [member](ServeOptions& o, std::string_view v) {
        o.*member = std::filesystem::path(v);
        return Status(Ok{});
    };
}

const std::map<std::string_view, Setter>& valued() {
    static const std::map<std::string_view, Setter> kValued = {
        {"--listen", listen},
        {"--device", device_url},
        {"--sim-board", sim_board},
        {"--scenario", path(&ServeOptions::scenario)},
        {"--time-factor", time_factor},
        {"--unit", [](ServeOptions& o, std::string_view v) { o.unit_file = std::filesystem::path(v); return Status(Ok{}); }},
        {"--unit-seed", unit_seed},
        {"--db", path(&ServeOptions::db)},
        {"--web-root", path(&ServeOptions::web_root)},
        {"--config", path(&ServeOptions::config)},
        {"--token-file", path(&ServeOptions::token_file)},
        {"--allow-origin", [](ServeOptions& o, std::string_view v) { o.allowed_origins.emplace_back(v); return Status(Ok{}); }},
        {"--allow-host", [](ServeOptions& o, std::string_view v) { o.allowed_hosts.emplace_back(v); return Status(Ok{}); }},
        {"--tls-cert", path(&ServeOptions::tls_cert)},
        {"--tls-key", path(&ServeOptions::tls_key)},
        {"--log-level", log_level},
        {"--mqtt", [](ServeOptions& o, std::string_view v) { o.mqtt.url = std::string(v); return Status(Ok{}); }},
        {"--mqtt-ca", [](ServeOptions& o, std::string_view v) { o.mqtt.ca_file = std::filesystem::path(v); return Status(Ok{}); }},
        {"--mqtt-user", [](ServeOptions& o, std::string_view v) { o.mqtt.username = std::string(v); return Status(Ok{}); }},
        {"--mqtt-password-file", [](ServeOptions& o, std::string_view v) { o.mqtt.password_file = std::filesystem::path(v); return Status(Ok{}); }},
        {"--mqtt-client-id", [](ServeOptions& o, std::string_view v) { o.mqtt.client_id = std::string(v); return Status(Ok{}); }},
        {"--cell", [](ServeOptions& o, std::string_view v) { o.mqtt.cell = std::string(v); return Status(Ok{}); }},
        {"--mqtt-prefix", [](ServeOptions& o, std::string_view v) { o.mqtt.topic_prefix = std::string(v); return Status(Ok{}); }},
    };
    return kValued;
}

std::filesystem::path default_db() {
    if (const char* state = std::getenv("XDG_STATE_HOME"); state && *state)
        return std::filesystem::path(state) / "armd" / "armd.db";
    return "armd.db";
}

Status check_tls_pair(const ServeOptions& o) {
    if (o.tls_cert.empty() != o.tls_key.empty()) {
        return make_error("usage", "give --tls-cert and --tls-key together");
    }
    return Ok{};
}

}  // namespace

std::filesystem::path shipped_arm_config() { return resource_path("config/al5d.json", ARMD_DEFAULT_CONFIG); }

std::filesystem::path shipped_firmware_image() {
    const auto image = resource_path("firmware/armfw.hex", ARMD_DEFAULT_FIRMWARE_HEX);
    return std::filesystem::is_regular_file(image) ? image : std::filesystem::path();
}

namespace {

void fill_defaults(ServeOptions& o) {
    if (o.db.empty()) o.db = default_db();
    if (o.token_file.empty()) o.token_file = o.db.string() + ".token";
    if (o.config.empty()) o.config = shipped_arm_config();
    if (o.scenario.empty()) o.scenario = resource_path("config/scenarios/default.json", ARMD_DEFAULT_SCENARIO);
    if (o.firmware_hex.empty()) o.firmware_hex = shipped_firmware_image();
    if (o.web_root.empty()) {
        const auto web_root = resource_path("web", ARMD_DEFAULT_WEB_ROOT);
        if (std::filesystem::is_directory(web_root)) o.web_root = web_root;
    }
}

// --help or a flag with its value (args[i + 1], then i is advanced past it).
Status parse_common(ServeOptions& options, Args args, std::size_t& i) {
    const std::string_view flag = args[i];
    if (flag == "--help" || flag == "-h") {
        options.help = true;
        return Ok{};
    }
    const auto it = valued().find(flag);
    if (it == valued().end()) return make_error("usage", "unknown option " + std::string(flag));
    if (i + 1 >= args.size()) return make_error("usage", std::string(flag) + " needs a value");
    return it->second(options, args[++i]);
}

}  // namespace

Result<ServeOptions> parse_serve_options(Args args) {
    ServeOptions options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view flag = args[i];
        if (flag == "--sim") options.sim = true;
        else if (flag == "--public-reads") options.public_reads = true;
        else if (auto set = parse_common(options, args, i); !set) return set.error();
    }
    if (options.sim && options.device_url) return make_error("usage", "give --sim or --device, not both");
    if (options.unit_file && options.unit_seed) return make_error("usage", "give --unit or --unit-seed, not both");
    if (options.sim_board_given && !options.sim) return make_error("usage", "--sim-board names the simulated board: it needs --sim");
    if ((options.unit_file || options.unit_seed) && !options.sim)
        return make_error("usage", "--unit and --unit-seed describe the simulated arm: they need --sim");
    if (auto pair = check_tls_pair(options); !pair) return pair.error();
    fill_defaults(options);
    return options;
}

Result<ServeOptions> parse_token_options(Args args) {
    static const std::set<std::string_view> kTokenFlags = {"--help", "-h", "--db", "--token-file",
                                                           "--listen", "--tls-cert", "--tls-key"};
    ServeOptions options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (!kTokenFlags.contains(args[i])) return make_error("usage", "unknown option " + std::string(args[i]));
        if (auto set = parse_common(options, args, i); !set) return set.error();
    }
    if (auto pair = check_tls_pair(options); !pair) return pair.error();
    fill_defaults(options);
    return options;
}

}  // namespace armd::app
