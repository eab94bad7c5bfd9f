// armd statics: gravity torque per servo at a pose, against its rating; the payload limit.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "app/arm_cli.hpp"
#include "app/subcommands.hpp"
#include "arm/paper_torques.hpp"
#include "arm/statics.hpp"

namespace armd::app {

namespace {

using nlohmann::json;

const ArmCommand kStatics{
    "statics",
    "[--payload GRAMS] [--stretched | --angles <5 angles deg>]\n"
    "  the pose defaults to --stretched (every joint 0: the arm straight out horizontally)",
    {{"--payload", 1}, {"--stretched", 0}, {"--angles", arm::kJointCount}}};

Result<arm::JointVector> statics_pose(const ParsedArgs& args) {
    if (args.has("--angles") && args.has("--stretched")) {
        return make_error("usage", "give either --stretched or --angles, not both");
    }
    if (!args.has("--angles")) return arm::stretched_pose();
    const auto v = parse_numbers(args.options.find("--angles")->second, "--angles");
    if (!v.ok()) return v.error();
    return joints_from_deg(v.value());
}

Result<double> payload_grams(const ParsedArgs& args) {
    if (!args.has("--payload")) return 0.0;
    const auto g = parse_number(args.value("--payload"), "--payload");
    if (g.ok() && g.value() < 0.0) return make_error("usage", "--payload must be >= 0 grams");
    return g;
}

json payload_json(const arm::ArmConfig& config, const Result<arm::PayloadLimit>& limit) {
    if (!limit.ok()) return {{"error", {{"code", limit.error().code}, {"message", limit.error().message}}}};
    if (limit->limiting_joint < 0) return {{"max_payload_g", nullptr}, {"limiting_joint", nullptr}};
    return {{"max_payload_g", limit->max_payload_kg * 1000.0},
            {"limiting_joint", config.joints[limit->limiting_joint].name}};
}

std::string payload_text(const arm::ArmConfig& config, const Result<arm::PayloadLimit>& limit) {
    if (!limit.ok()) return limit.error().message;
    if (limit->limiting_joint < 0) return "unbounded (no servo carries the payload's weight)";
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%.1f g (the %s servo reaches its rating first)",
                  limit->max_payload_kg * 1000.0,
                  config.joints[limit->limiting_joint].name.c_str());
    return buffer;
}

// The paper computed its table in the stretched pose only; show its own figures beside ours.
json paper_json(double payload_g) {
    const auto printed = arm::paper_torques_kgcm(payload_g, arm::PaperFormula::as_printed);
    const auto corrected = arm::paper_torques_kgcm(payload_g, arm::PaperFormula::corrected);
    return {{"numbering", "T2 gripper, T3 wrist_rotate, T4 wrist, T5 elbow, T6 shoulder"},
            {"as_printed_kgcm", printed},
            {"corrected_kgcm", corrected}};
}

void print_text(const arm::ArmConfig& config, const arm::JointVector& q, double payload_g,
                bool stretched) {
    const auto loads = arm::torque_loads(config, q, payload_g / 1000.0);
    std::printf("payload %.1f g, pose (deg):", payload_g);
    for (int i = 0; i < arm::kJointCount; ++i) std::printf(" %.3f", q[i] / kDeg);
    std::printf("\n%-13s %10s %10s %8s  %s\n", "joint", "kg*cm", "rated", "load", "servo");
    for (int i = 0; i < arm::kJointCount; ++i) {
        const arm::TorqueLoad& l = loads[static_cast<std::size_t>(i)];
        std::printf("%-13s %10.3f %10.3f %7.1f%%  %s%s\n", config.joints[i].name.c_str(),
                    l.torque_nm * arm::kKgCmPerNm, l.rated_nm * arm::kKgCmPerNm,
                    100.0 * l.ratio(), config.joints[i].servo.model.c_str(),
                    l.within_rating() ? "" : "  OVER RATING");
    }
    std::cout << "max payload here: " << payload_text(config, arm::max_payload(config, q)) << '\n';
    if (!stretched) return;
    const auto printed = arm::paper_torques_kgcm(payload_g, arm::PaperFormula::as_printed);
    const auto corrected = arm::paper_torques_kgcm(payload_g, arm::PaperFormula::corrected);
    std::printf("paper's formulas, its lengths (kg*cm)  T2 %.3f  T3 %.3f  T4 %.3f  T5 %.3f "
                "(corrected %.3f)  T6 %.3f\n",
                printed[0], printed[1], printed[2], printed[3], corrected[3], printed[4]);
}

json statics_json(const arm::ArmConfig& config, const arm::JointVector& q, double payload_g,
                  bool stretched) {
    const auto loads = arm::torque_loads(config, q, payload_g / 1000.0);
    json out;
    out["payload_g"] = payload_g;
    out["angles_deg"] = angles_deg_json(q);
    out["joints"] = json::array();
    for (int i = 0; i < arm::kJointCount; ++i) {
        const arm::TorqueLoad& l = loads[static_cast<std::size_t>(i)];
        out["joints"].push_back({{"name", config.joints[i].name},
                                 {"servo", config.joints[i].servo.model},
                                 {"torque_nm", l.torque_nm},
                                 {"torque_kgcm", l.torque_nm * arm::kKgCmPerNm},
                                 {"rated_kgcm", l.rated_nm * arm::kKgCmPerNm},
                                 {"load_percent", 100.0 * l.ratio()},
                                 {"within_rating", l.within_rating()}});
    }
    out["max_payload"] = payload_json(config, arm::max_payload(config, q));
    if (stretched) out["paper"] = paper_json(payload_g);
    return out;
}

}  // namespace

int run_statics(Args args) {
    auto prepared = prepare(kStatics, args);
    if (const int* status = std::get_if<int>(&prepared)) return *status;
    const ArmInvocation& run = std::get<ArmInvocation>(prepared);
    if (!run.args.positionals.empty()) {
        return fail(kStatics, run.json,
                    make_error("usage", "unexpected argument " +
                                            std::string(run.args.positionals.front())));
    }
    const auto q = statics_pose(run.args);
    if (!q.ok()) return fail(kStatics, run.json, q.error());
    const auto payload = payload_grams(run.args);
    if (!payload.ok()) return fail(kStatics, run.json, payload.error());
    const bool stretched = !run.args.has("--angles");
    if (run.json) {
        print_json(statics_json(run.config, q.value(), payload.value(), stretched));
    } else {
        print_text(run.config, q.value(), payload.value(), stretched);
    }
    return 0;
}

}  // namespace armd::app
