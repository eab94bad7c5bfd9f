// armd: the appliance's one program. Each subcommand lives in its own file.
#include <array>
#include <iostream>
#include <string_view>
#include <vector>

#include "app/subcommands.hpp"

namespace {

struct Subcommand {
    std::string_view name;
    std::string_view summary;
    armd::app::SubcommandFn run;
};

constexpr std::array kSubcommands = {
    Subcommand{"serve", "the appliance: HTTP/WebSocket API and the page, on the arm or the simulator",
               armd::app::run_serve},
    Subcommand{"token", "the page's address with the API token, as armd serve's first start printed it",
               armd::app::run_token},
    Subcommand{"firmware", "flash the board's firmware through its bootloader, and check it runs",
               armd::app::run_firmware},
    Subcommand{"doctor", "check the board before a sort: port, firmware, settings, servos, sensor",
               armd::app::run_doctor},
    Subcommand{"program", "programs in files: import, export, check and run them on a running armd",
               armd::app::run_program},
    Subcommand{"fleet", "every cell on an MQTT broker: a live table, JSON lines, or a page (fleet serve)",
               armd::app::run_fleet},
    Subcommand{"fk", "forward kinematics: link frames and grip pose for 5 joint angles (deg)",
               armd::app::run_fk},
    Subcommand{"ik", "inverse kinematics: every solution for a grip point (mm) and pitch (deg)",
               armd::app::run_ik},
    Subcommand{"statics", "gravity torque per servo against its rating, maximum payload",
               armd::app::run_statics},
    Subcommand{"workspace", "sample the reachable workspace, write the point cloud",
               armd::app::run_workspace},
};

void print_help(std::ostream& out) {
    out << "usage: armd <subcommand> [options]   (armd <subcommand> --help for its options)\n\n"
           "subcommands:\n";
    for (const Subcommand& s : kSubcommands) {
        out << "  " << s.name << std::string(12 - s.name.size(), ' ') << s.summary << '\n';
    }
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string_view> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        print_help(args.empty() ? std::cerr : std::cout);
        return args.empty() ? 2 : 0;
    }
    for (const Subcommand& s : kSubcommands) {
        if (s.name == args[0]) return s.run(armd::app::Args(args).subspan(1));
    }
    std::cerr << "armd: unknown subcommand '" << args[0] << "'\n\n";
    print_help(std::cerr);
    return 2;
}
