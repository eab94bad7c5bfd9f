// armd fleet: every cell on a broker, as a live table, JSON lines, or a page (armd fleet serve);
// docs/fleet.md "Plant view".
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>

#include "api/api_token.hpp"
#include "api/server.hpp"
#include "app/arm_cli.hpp"
#include "app/page_address.hpp"
#include "app/subcommands.hpp"
#include "common/log.hpp"
#include "common/resource_path.hpp"
#include "fleet/fleet_api.hpp"
#include "fleet/fleet_subscriber.hpp"
#include "fleet/fleet_table.hpp"
#include "fleet/snapshot_pacer.hpp"

namespace armd::app {

namespace {

using namespace std::chrono_literals;
using fleet::Snapshot;

// The least time between two outputs: a table redrawn faster cannot be read, and a page or a
// script gains nothing from more.
constexpr auto kOutputInterval = 1s;

const char* const kUsage =
    "usage: armd fleet --mqtt URL [--json] [--once-after SECONDS] [broker options]\n"
    "       armd fleet serve --mqtt URL [--listen HOST:PORT] [serve options] [broker options]\n"
    "  Every cell publishing to the broker: online, link, job, objects per minute, counts per class.\n"
    "  --json                 one Fleet document per line (docs/fleet.md \"Plant view\") instead of the table\n"
    "  --once-after SECONDS   print one snapshot SECONDS after the broker accepted the connection, then\n"
    "                         exit; exit 1 if it has not accepted it within SECONDS either\n"
    "broker options:\n"
    "  --mqtt URL             the broker: mqtt://host[:port] or mqtts://host[:port]\n"
    "  --mqtt-ca FILE         mqtts: the broker's CA certificate (default the system's CAs)\n"
    "  --mqtt-user NAME       the broker's username; one that may only read is enough\n"
    "  --mqtt-password-file F its password, read from a file (never on the command line)\n"
    "  --mqtt-prefix PREFIX   the cells' topic prefix (default armd)\n"
    "  --mqtt-client-id ID    this view's client id (default armd-fleet-<host>-<pid>)\n"
    "serve options:\n"
    "  --listen HOST:PORT     where to serve the page and GET /api/fleet (default 127.0.0.1:8090)\n"
    "  --web-root DIR         the page's files (default the repository's web/dist/fleet when built)\n"
    "  --token-file PATH      reads need this API token (created 0600 at first start); without it\n"
    "                         reads are open: the page controls nothing\n"
    "  --allow-host NAME      another name the page answers to (IP addresses, localhost and this\n"
    "                         machine's name need none)\n";

const std::vector<OptionSpec> kBrokerOptions = {{"--mqtt", 1},          {"--mqtt-ca", 1},     {"--mqtt-user", 1},
                                                {"--mqtt-password-file", 1}, {"--mqtt-prefix", 1}, {"--mqtt-client-id", 1},
                                                {"--help", 0}};
const std::vector<OptionSpec> kWatchOptions = {{"--json", 0}, {"--once-after", 1}};
const std::vector<OptionSpec> kServeOptions = {{"--listen", 1}, {"--web-root", 1}, {"--token-file", 1}, {"--allow-host", 1}};

int usage_error(const std::string& message) {
    std::cerr << "armd fleet: " << message << "\n\n" << kUsage;
    return kExitUsage;
}

int refused(const std::string& message) {
    std::cerr << "armd fleet: " << message << '\n';
    return kExitRefused;
}

// A setting given wrong (a URL that is not MQTT, an unreadable password file) is the command
// line's fault as much as a flag misspelt; only the latter needs the usage to be shown again.
int bad_setting(const Error& error) {
    if (error.code == "usage") return usage_error(error.message);
    std::cerr << "armd fleet: " << error.message << '\n';
    return kExitUsage;
}

// Unique per process: two views with one client id would take the broker's session from each other.
std::string default_client_id() {
    return "armd-fleet-" + host_name() + "-" + std::to_string(::getpid());
}

// resolve_mqtt_config names the config file's member at fault; here the flag is what was typed.
Error named_by_flag(Error error) {
    static const std::map<std::string, std::string, std::less<>> kFlags = {
        {"url", "--mqtt"}, {"ca_file", "--mqtt-ca"}, {"password_file", "--mqtt-password-file"},
        {"topic_prefix", "--mqtt-prefix"}, {"client_id", "--mqtt-client-id"}};
    const auto flag = kFlags.find(error.field);
    if (flag != kFlags.end() && error.message.starts_with(error.field))
        error.message = flag->second + error.message.substr(error.field.size());
    return error;
}

mqtt::MqttFlags broker_flags(const ParsedArgs& args) {
    const auto text = [&](std::string_view name) -> std::optional<std::string> {
        return args.has(name) ? std::optional<std::string>(args.value(name)) : std::nullopt;
    };
    mqtt::MqttFlags flags;
    flags.url = text("--mqtt");
    if (args.has("--mqtt-ca")) flags.ca_file = std::filesystem::path(args.value("--mqtt-ca"));
    flags.username = text("--mqtt-user");
    if (args.has("--mqtt-password-file")) flags.password_file = std::filesystem::path(args.value("--mqtt-password-file"));
    flags.topic_prefix = text("--mqtt-prefix");
    flags.client_id = text("--mqtt-client-id").value_or(default_client_id());
    return flags;
}

// Checked as a cell's settings are (URL, CA, password file, prefix), with error code
// "invalid_config" naming the flag.
Result<mqtt::MqttConfig> broker_config(const ParsedArgs& args) {
    if (!args.has("--mqtt")) return make_error("usage", "--mqtt URL is required: the broker the cells publish to");
    // A cell's name is a publisher's setting: a view has none, and this one only has to pass the check.
    auto config = mqtt::resolve_mqtt_config(nlohmann::json::object(), broker_flags(args), "fleet");
    if (!config) return named_by_flag(config.error());
    return std::move(**config);
}

// Where the snapshots go; false once stdout is gone (a reader that left), which ends the command.
class Printer {
public:
    Printer(bool json, bool terminal) : json_(json), terminal_(terminal) {}

    bool print(const Snapshot& snapshot) const {
        std::string text = json_ ? fleet::snapshot_json(snapshot).dump() + "\n" : fleet::render_table(snapshot);
        // On a terminal the table is redrawn in place; in a pipe a blank line parts one from the next.
        if (!json_) text = terminal_ ? "\x1b[H\x1b[2J" + text : text + "\n";
        return std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0;
    }

private:
    bool json_;
    bool terminal_;
};

Result<std::chrono::milliseconds> once_after(const ParsedArgs& args) {
    const auto seconds = parse_number(args.value("--once-after"), "--once-after");
    if (!seconds) return seconds.error();
    if (*seconds <= 0 || *seconds > 3600) return make_error("usage", "--once-after takes seconds in (0, 3600]");
    return std::chrono::milliseconds(static_cast<std::int64_t>(*seconds * 1000));
}

int watch(const mqtt::MqttConfig& broker, const Printer& printer) {
    boost::asio::io_context io;
    std::unique_ptr<fleet::FleetSubscriber> subscriber;
    fleet::SnapshotPacer pacer(
        io.get_executor(), kOutputInterval, [&](auto now) { return subscriber->snapshot(now); },
        [&](const Snapshot& snapshot) {
            if (!printer.print(snapshot)) io.stop();
        });
    auto started = fleet::FleetSubscriber::start(io.get_executor(), broker, [&] { pacer.poke(); });
    if (!started) return refused(started.error().message);
    subscriber = std::move(started).value();
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](boost::system::error_code ec, int) {
        if (!ec) io.stop();
    });
    io.run();
    return 0;
}

// The retained `online`, `status` and `counts` of every cell arrive right after the subscription,
// so a snapshot a little after the connection holds every cell's present state.
int snapshot_once(const mqtt::MqttConfig& broker, const Printer& printer, std::chrono::milliseconds after) {
    boost::asio::io_context io;
    boost::asio::steady_timer timer(io, after);  // first the connection's deadline, then the snapshot's time
    std::unique_ptr<fleet::FleetSubscriber> subscriber;
    bool connected = false;
    int status = 0;
    const auto done = [&](boost::system::error_code ec) {
        if (ec) return;
        if (!connected) {
            const auto& why = subscriber->broker().last_error;
            char seconds[32];
            std::snprintf(seconds, sizeof seconds, "%g", static_cast<double>(after.count()) / 1000);
            status = refused("the broker " + broker.url + " did not accept the connection within " + seconds +
                             " s: " + why.value_or("no answer"));
        } else if (!printer.print(subscriber->snapshot(std::chrono::steady_clock::now()))) {
            status = kExitRefused;
        }
        io.stop();
    };
    auto started = fleet::FleetSubscriber::start(io.get_executor(), broker, [&] {
        if (connected || !subscriber->broker().connected) return;
        connected = true;
        timer.expires_after(after);
        timer.async_wait(done);
    });
    if (!started) return refused(started.error().message);
    subscriber = std::move(started).value();
    timer.async_wait(done);
    io.run();
    return status;
}

int run_watch(const ParsedArgs& args) {
    auto broker = broker_config(args);
    if (!broker) return bad_setting(broker.error());
    // On a terminal a log line would be drawn over; what the link says is in the table's first line.
    log::set_level(log::Level::warn);
    // A reader that left (`| head`) ends the command through a failed write, not a signal.
    std::signal(SIGPIPE, SIG_IGN);
    if (!args.has("--once-after")) return watch(*broker, Printer(args.has("--json"), ::isatty(STDOUT_FILENO) == 1));
    const auto after = once_after(args);
    if (!after) return usage_error(after.error().message);
    return snapshot_once(*broker, Printer(args.has("--json"), false), *after);
}

struct PageOptions {
    std::string address = "127.0.0.1";
    std::uint16_t port = 8090;
    std::filesystem::path web_root;
    std::filesystem::path token_file;  // empty: reads are open
    std::vector<std::string> allowed_hosts;
};

Status parse_listen(std::string_view value, PageOptions& options) {
    const Error bad = make_error("usage", "--listen: expected HOST:PORT, got '" + std::string(value) + "'");
    const auto colon = value.rfind(':');
    if (colon == std::string_view::npos || colon == 0) return bad;
    const auto port = parse_number(value.substr(colon + 1), "--listen");
    if (!port || *port < 0 || *port > 65535 || *port != std::floor(*port)) return bad;
    options.address = std::string(value.substr(0, colon));
    options.port = static_cast<std::uint16_t>(*port);
    return Ok{};
}

// The page built from web/ (docs/web.md): installed beside the program, or in the checkout.
std::filesystem::path default_web_root() {
    const auto root = resource_path("web/fleet", std::filesystem::path(ARMD_DEFAULT_WEB_ROOT) / "fleet");
    if (std::filesystem::is_directory(root)) return root;
    log::warn("fleet.no_page", {{"looked_in", root.string()}, {"hint", "cd web && npm run build"}});
    return {};
}

Result<PageOptions> page_options(const ParsedArgs& args) {
    PageOptions options;
    if (args.has("--listen")) {
        if (auto set = parse_listen(args.value("--listen"), options); !set) return set.error();
    }
    options.web_root = args.has("--web-root") ? std::filesystem::path(args.value("--web-root")) : default_web_root();
    if (args.has("--token-file")) options.token_file = args.value("--token-file");
    if (args.has("--allow-host")) options.allowed_hosts.emplace_back(args.value("--allow-host"));
    return options;
}

// Reads are open unless a token file is given: the page and its API control nothing, and show no
// more than any reader of the broker sees. The server still keeps a token for its own routes (the
// lease, which moves nothing here): then one nobody is told. `created` is the token when this
// start made the file, for the page's address.
Result<std::string> page_token(const PageOptions& o, std::string& created) {
    if (o.token_file.empty()) return api::generate_token();
    return api::load_or_create_token(o.token_file, [&created](std::string_view token) { created = token; });
}

api::ServerConfig server_config(const PageOptions& o) {
    api::ServerConfig config;
    config.address = o.address;
    config.port = o.port;
    config.web_root = o.web_root;
    config.public_reads = o.token_file.empty();
    config.allowed_hosts = machine_names();
    config.allowed_hosts.insert(config.allowed_hosts.end(), o.allowed_hosts.begin(), o.allowed_hosts.end());
    return config;
}

int serve_page(const mqtt::MqttConfig& broker, const PageOptions& o) {
    std::signal(SIGPIPE, SIG_IGN);
    std::string created;
    auto token = page_token(o, created);
    if (!token) return refused(token.error().message);
    boost::asio::io_context io;
    api::Server server(io, server_config(o), *token);
    std::unique_ptr<fleet::FleetSubscriber> subscriber;
    fleet::add_fleet_api(server, [&] { return subscriber->snapshot(std::chrono::steady_clock::now()); });
    fleet::SnapshotPacer pacer(
        io.get_executor(), kOutputInterval, [&](auto now) { return subscriber->snapshot(now); },
        [&](const Snapshot& snapshot) { fleet::publish_fleet(server, snapshot); });
    auto started = fleet::FleetSubscriber::start(io.get_executor(), broker, [&] { pacer.poke(); });
    if (!started) return refused(started.error().message);
    subscriber = std::move(started).value();
    if (auto listening = server.start(); !listening) return refused(listening.error().message);
    std::cout << "page: " << page_address(o.address, server.port(), false, created) << std::endl;
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](boost::system::error_code ec, int signal) {
        if (ec) return;
        log::info("fleet.signal", {{"signal", signal}});
        server.stop();
        io.stop();
    });
    io.run();
    return 0;
}

int run_page(const ParsedArgs& args) {
    auto broker = broker_config(args);
    if (!broker) return bad_setting(broker.error());
    auto options = page_options(args);
    if (!options) return usage_error(options.error().message);
    return serve_page(*broker, *options);
}

std::vector<OptionSpec> options_of(const std::vector<OptionSpec>& own) {
    std::vector<OptionSpec> all = kBrokerOptions;
    all.insert(all.end(), own.begin(), own.end());
    return all;
}

}  // namespace

int run_fleet(Args args) {
    const bool serving = !args.empty() && args[0] == "serve";
    const auto parsed = parse_args(serving ? args.subspan(1) : args, options_of(serving ? kServeOptions : kWatchOptions));
    if (!parsed) return usage_error(parsed.error().message);
    if (parsed->has("--help")) {
        std::cout << kUsage;
        return 0;
    }
    if (!parsed->positionals.empty()) return usage_error("unexpected argument '" + std::string(parsed->positionals[0]) + "'");
    try {
        return serving ? run_page(*parsed) : run_watch(*parsed);
    } catch (const std::exception& refusal) {
        return refused(refusal.what());
    }
}

}  // namespace armd::app
