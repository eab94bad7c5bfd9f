#pragma once
// What the arm subcommands share: the common options (--json, --config, --help), loading the
// arm config, reporting errors in text or JSON, and unit conversion at the command line.
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "app/cli_args.hpp"
#include "arm/arm_config.hpp"
#include "arm/joint.hpp"
#include "common/units.hpp"

namespace armd::app {

// Exit statuses: 0 done, 1 the request cannot be honoured (unreachable, overloaded, bad config),
// 2 the command line is wrong.
inline constexpr int kExitRefused = 1;
inline constexpr int kExitUsage = 2;

struct ArmCommand {
    std::string_view name;
    std::string_view usage;   // printed by --help and after a usage error
    std::vector<OptionSpec> options;   // besides the common ones
};

// What run() hands a subcommand once the common options are handled.
struct ArmInvocation {
    ParsedArgs args;
    arm::ArmConfig config;
    bool json = false;
};

// Parses the arguments, answers --help, loads the config (--config, else $ARMD_CONFIG, else the
// shipped config/al5d.json). Returns the exit status to stop with, or the invocation to run.
std::variant<int, ArmInvocation> prepare(const ArmCommand& command, Args args);

// Reports a failure (stderr; with --json also {"error": {...}} on stdout) and returns the status.
int fail(const ArmCommand& command, bool json, const Error& error);

// Joint angles from 5 degree values.
arm::JointVector joints_from_deg(std::span<const double> deg);
nlohmann::json angles_deg_json(const arm::JointVector& q);

// Pulse per joint for q, or null for a joint whose pulse is outside its servo's range.
nlohmann::json pulses_json(const arm::ArmConfig& config, const arm::JointVector& q);

// Joints of q outside their limits, by name; empty if none.
std::vector<std::string> joints_outside_limits(const arm::ArmConfig& config,
                                               const arm::JointVector& q);

void print_json(const nlohmann::json& document);

}  // namespace armd::app
