// armd workspace: sample the reachable workspace, summarise it, write the point cloud.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "app/arm_cli.hpp"
#include "app/subcommands.hpp"
#include "arm/workspace.hpp"

namespace armd::app {

namespace {

using nlohmann::json;

constexpr int kDefaultSamples = 20000;
constexpr int kMaxSamples = 10'000'000;

const ArmCommand kWorkspace{
    "workspace",
    "[--samples N] [--seed S] [--out FILE.csv]\n"
    "  N random configurations inside the joint limits (default 20000); FILE gets the cloud",
    {{"--samples", 1}, {"--seed", 1}, {"--out", 1}}};

Result<int> integer_option(const ParsedArgs& args, std::string_view name, int fallback, int lo,
                           int hi) {
    if (!args.has(name)) return fallback;
    const auto v = parse_number(args.value(name), name);
    if (!v.ok()) return v.error();
    if (v.value() != std::floor(v.value()) || v.value() < lo || v.value() > hi) {
        return make_error("usage", std::string(name) + " must be a whole number in " +
                                       std::to_string(lo) + ".." + std::to_string(hi));
    }
    return static_cast<int>(v.value());
}

json report_json(const arm::WorkspaceReport& r) {
    json bands = json::array();
    for (const arm::EnvelopeBand& b : r.envelope) {
        bands.push_back({{"z_min_mm", b.z_min_m / kMm}, {"z_max_mm", b.z_max_m / kMm},
                         {"radius_min_mm", b.radius_min_m / kMm},
                         {"radius_max_mm", b.radius_max_m / kMm}, {"points", b.points}});
    }
    return {{"samples", r.samples},
            {"kept", r.kept},
            {"max_radius_mm", r.max_radius_m / kMm},
            {"max_reach_from_shoulder_mm", r.max_reach_m / kMm},
            {"z_min_mm", r.z_min_m / kMm},
            {"z_max_mm", r.z_max_m / kMm},
            {"envelope", bands}};
}

void print_text(const arm::WorkspaceReport& r) {
    std::printf("%d samples, %d clear the table\n", r.samples, r.kept);
    std::printf("max radius from the base axis %.1f mm, max reach from the shoulder %.1f mm\n",
                r.max_radius_m / kMm, r.max_reach_m / kMm);
    std::printf("grip point z %.1f .. %.1f mm\nenvelope (side view):\n", r.z_min_m / kMm,
                r.z_max_m / kMm);
    std::printf("  %18s %22s %8s\n", "z_mm", "radius_mm", "points");
    for (const arm::EnvelopeBand& b : r.envelope) {
        std::printf("  %8.1f .. %6.1f %10.1f .. %8.1f %8d\n", b.z_min_m / kMm, b.z_max_m / kMm,
                    b.radius_min_m / kMm, b.radius_max_m / kMm, b.points);
    }
}

}  // namespace

int run_workspace(Args args) {
    auto prepared = prepare(kWorkspace, args);
    if (const int* status = std::get_if<int>(&prepared)) return *status;
    const ArmInvocation& run = std::get<ArmInvocation>(prepared);
    if (!run.args.positionals.empty()) {
        return fail(kWorkspace, run.json,
                    make_error("usage", "unexpected argument " +
                                            std::string(run.args.positionals.front())));
    }
    const auto samples = integer_option(run.args, "--samples", kDefaultSamples, 1, kMaxSamples);
    if (!samples.ok()) return fail(kWorkspace, run.json, samples.error());
    const auto seed = integer_option(run.args, "--seed", 1, 0, 1'000'000'000);
    if (!seed.ok()) return fail(kWorkspace, run.json, seed.error());
    const arm::WorkspaceReport report = arm::sample_workspace(
        run.config, samples.value(), static_cast<std::uint64_t>(seed.value()));
    if (run.args.has("--out")) {
        const std::string path(run.args.value("--out"));
        std::ofstream out(path);
        if (out) arm::write_cloud_csv(out, report.points);
        if (!out) {
            return fail(kWorkspace, run.json,
                        make_error("io_error", "cannot write the point cloud to " + path));
        }
    }
    if (run.json) {
        print_json(report_json(report));
    } else {
        print_text(report);
    }
    return 0;
}

}  // namespace armd::app
