#include "app/arm_cli.hpp"

#include <cstdlib>
#include <iostream>

#include "app/serve_options.hpp"
#include "arm/config_loader.hpp"
#include "arm/servo_calibration.hpp"

namespace armd::app {

namespace {

const std::vector<OptionSpec> kCommonOptions = {{"--json", 0}, {"--config", 1}, {"--help", 0}};

std::string config_path(const ParsedArgs& args) {
    if (args.has("--config")) return std::string(args.value("--config"));
    if (const char* env = std::getenv("ARMD_CONFIG"); env != nullptr && *env != '\0') return env;
    return shipped_arm_config().string();
}

void print_usage(const ArmCommand& command, std::ostream& out) {
    out << "usage: armd " << command.name << ' ' << command.usage << "\n"
        << "common options: --json (machine-readable output), --config FILE (default "
           "$ARMD_CONFIG, else "
        << shipped_arm_config().string() << ")\n";
}

}  // namespace

std::variant<int, ArmInvocation> prepare(const ArmCommand& command, Args args) {
    std::vector<OptionSpec> specs = kCommonOptions;
    specs.insert(specs.end(), command.options.begin(), command.options.end());
    auto parsed = parse_args(args, specs);
    if (!parsed.ok()) return fail(command, false, parsed.error());
    if (parsed->has("--help")) {
        print_usage(command, std::cout);
        return 0;
    }
    const bool json = parsed->has("--json");
    auto config = arm::load_arm_config(config_path(parsed.value()));
    if (!config.ok()) return fail(command, json, config.error());
    return ArmInvocation{std::move(parsed).value(), std::move(config).value(), json};
}

int fail(const ArmCommand& command, bool json, const Error& error) {
    std::cerr << "armd " << command.name << ": " << error.message << '\n';
    if (error.code == "usage") {
        print_usage(command, std::cerr);
        return kExitUsage;
    }
    if (json) print_json({{"error", {{"code", error.code}, {"message", error.message}}}});
    return kExitRefused;
}

arm::JointVector joints_from_deg(std::span<const double> deg) {
    arm::JointVector q;
    for (int i = 0; i < arm::kJointCount; ++i) q[i] = deg[static_cast<std::size_t>(i)] * kDeg;
    return q;
}

nlohmann::json angles_deg_json(const arm::JointVector& q) {
    nlohmann::json out = nlohmann::json::array();
    for (int i = 0; i < arm::kJointCount; ++i) out.push_back(q[i] / kDeg);
    return out;
}

nlohmann::json pulses_json(const arm::ArmConfig& config, const arm::JointVector& q) {
    nlohmann::json out = nlohmann::json::object();
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto pulse = arm::pulse_for_angle(config.joints[i].calibration, q[i]);
        out[config.joints[i].name] = pulse.ok() ? nlohmann::json(pulse.value()) : nullptr;
    }
    return out;
}

std::vector<std::string> joints_outside_limits(const arm::ArmConfig& config,
                                               const arm::JointVector& q) {
    std::vector<std::string> out;
    for (int i = 0; i < arm::kJointCount; ++i) {
        if (!config.joints[i].limits.contains(q[i])) out.push_back(config.joints[i].name);
    }
    return out;
}

void print_json(const nlohmann::json& document) { std::cout << document.dump(2) << '\n'; }

}  // namespace armd::app
