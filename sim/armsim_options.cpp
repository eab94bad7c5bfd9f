#include "sim/armsim_options.hpp"

#include <algorithm>
#include <charconv>

namespace armd::sim {
namespace {

constexpr const char* kUsage =
    "usage: armsim [--scenario FILE] [--config FILE] [--time-factor N] [--link PATH] [--no-pty]\n"
    "              [--tcp PORT] [--firmware ELF] [--bootloader HEX] [--seed N] [--boot-delay-ms MS]\n"
    "              [--unit FILE | --unit-seed N]  (the arm as built: docs/simulator.md \"Units\")\n"
    "              [--board botboarduino|ssc32u] [--baud 9600|38400|115200] [--ir-input A..H]\n"
    "  --board ssc32u: a Lynxmotion SSC-32U instead of the BotBoarduino (docs/simulator.md \"SSC-32U\");\n"
    "  --baud (default 9600) and --ir-input (the sensor's analog input, default A) are only for it\n"
    "Control: JSON lines on stdin, e.g. {\"cmd\":\"truth\"}, {\"cmd\":\"unplug\",\"ms\":2000},\n"
    "  {\"cmd\":\"line\",\"garbage\":0.01,\"drop\":0}, {\"cmd\":\"reset\"}, {\"cmd\":\"sensor\",\"fault\":\"stuck\"}";

Error usage(const std::string& why) { return make_error("usage", why + "\n" + kUsage); }

template <typename T>
bool parse_number(const std::string& text, T& out) {
    if constexpr (std::is_floating_point_v<T>) {
        try {
            std::size_t used = 0;
            out = static_cast<T>(std::stod(text, &used));
            return used == text.size();
        } catch (const std::exception&) {
            return false;
        }
    } else {
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
        return ec == std::errc{} && end == text.data() + text.size();
    }
}

bool parse_board(const std::string& text, BoardKind& out) {
    if (text == "botboarduino") out = BoardKind::botboarduino;
    else if (text == "ssc32u") out = BoardKind::ssc32u;
    else return false;
    return true;
}

bool parse_baud(const std::string& text, std::uint32_t& out) {
    return parse_number(text, out) && std::find(kSsc32uBauds.begin(), kSsc32uBauds.end(), out) != kSsc32uBauds.end();
}

bool parse_input(const std::string& text, char& out) {
    if (text.size() != 1 || text[0] < 'A' || text[0] > 'H') return false;
    out = text[0];
    return true;
}

// What a flag with a fixed set of values takes, for its usage error.
std::string allowed(const std::string& flag) {
    if (flag == "--board") return " (botboarduino or ssc32u)";
    if (flag == "--baud") return " (9600, 38400 or 115200)";
    if (flag == "--ir-input") return " (A..H)";
    return "";
}

}  // namespace

Result<ArmsimOptions> parse_armsim_options(const std::vector<std::string>& args,
                                           const std::filesystem::path& config_dir) {
    ArmsimOptions options;
    options.config = config_dir / "al5d.json";
    options.scenario = config_dir / "scenarios" / "default.json";
    std::optional<std::string> ssc32u_flag;  // the last flag given that only an SSC-32U takes
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& flag = args[i];
        if (flag == "--no-pty") {
            options.sim.pty = false;
            continue;
        }
        if (flag == "--help" || flag == "-h") return usage("");
        if (i + 1 == args.size()) return usage(flag + " needs a value");
        const std::string& value = args[++i];
        bool ok = true;
        if (flag == "--scenario") options.scenario = value;
        else if (flag == "--config") options.config = value;
        else if (flag == "--link") options.sim.pty_link = value;
        else if (flag == "--firmware") options.sim.firmware_elf = value;
        else if (flag == "--bootloader") options.sim.bootloader_hex = value;
        else if (flag == "--time-factor") ok = parse_number(value, options.sim.time_factor) && options.sim.time_factor > 0;
        else if (flag == "--tcp") ok = parse_number(value, options.sim.tcp_port.emplace());
        else if (flag == "--seed") ok = parse_number(value, options.sim.seed);
        else if (flag == "--boot-delay-ms") ok = parse_number(value, options.sim.boot_delay_ms);
        else if (flag == "--unit") options.unit_file = value;
        else if (flag == "--unit-seed") ok = parse_number(value, options.unit_seed.emplace());
        else if (flag == "--board") ok = parse_board(value, options.sim.board);
        else if (flag == "--baud") ok = parse_baud(value, options.sim.ssc32u.baud);
        else if (flag == "--ir-input") ok = parse_input(value, options.sim.ssc32u.ir_input);
        else return usage("unknown option " + flag);
        if (!ok) return usage("bad value for " + flag + ": " + value + allowed(flag));
        if (flag == "--baud" || flag == "--ir-input") ssc32u_flag = flag;
    }
    if (ssc32u_flag && options.sim.board != BoardKind::ssc32u) return usage(*ssc32u_flag + " needs --board ssc32u");
    if (options.sim.board == BoardKind::ssc32u && (options.sim.firmware_elf || options.sim.bootloader_hex))
        return usage("--board ssc32u takes no --firmware or --bootloader (the SSC-32U runs its own firmware)");
    if (!options.sim.pty && !options.sim.tcp_port) return usage("--no-pty needs --tcp");
    if (options.unit_file && options.unit_seed) return usage("give --unit or --unit-seed, not both");
    return options;
}

}  // namespace armd::sim
