// armd fk and armd ik.
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "app/arm_cli.hpp"
#include "app/subcommands.hpp"
#include "arm/inverse_kinematics.hpp"
#include "arm/kinematics.hpp"

namespace armd::app {

namespace {

using nlohmann::json;

// Names of link_frames() entries: frame 4 shares the wrist's origin but turns with the pitch.
constexpr std::array<std::string_view, arm::kJointCount + 1> kFrameNames = {
    "base", "shoulder", "elbow", "wrist", "wrist_roll", "grip"};

const ArmCommand kFk{"fk", "<base> <shoulder> <elbow> <wrist> <wrist_rotate>   (degrees)", {}};
const ArmCommand kIk{"ik",
                     "<x_mm> <y_mm> <z_mm> <pitch_deg> [roll_deg] [--from <5 angles deg>]\n"
                     "  --from: the current configuration; the nearest usable solution is "
                     "chosen (default: 0 90 -90 0 0)",
                     {{"--from", arm::kJointCount}}};

json point_json(const Eigen::Vector3d& p_m) {
    return {{"x_mm", p_m.x() / kMm}, {"y_mm", p_m.y() / kMm}, {"z_mm", p_m.z() / kMm}};
}

json pose_json(const arm::Pose& pose) {
    json out = point_json(pose.position_m);
    out["pitch_deg"] = pose.pitch_rad / kDeg;
    out["roll_deg"] = pose.roll_rad / kDeg;
    return out;
}

std::string fmt(double v, int decimals = 3) {
    // Rounding noise would otherwise print as "-0.000".
    if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    return buffer;
}

std::string pose_text(const arm::Pose& pose) {
    const Eigen::Vector3d p = pose.position_m / kMm;
    return "x " + fmt(p.x()) + "  y " + fmt(p.y()) + "  z " + fmt(p.z()) + " mm, pitch " +
           fmt(pose.pitch_rad / kDeg) + " deg, roll " + fmt(pose.roll_rad / kDeg) + " deg";
}

std::string angles_text(const arm::JointVector& q) {
    std::string out;
    for (int i = 0; i < arm::kJointCount; ++i) out += fmt(q[i] / kDeg, 3) + ' ';
    return out;
}

void print_fk_text(const arm::ArmConfig& config, const arm::JointVector& q) {
    const arm::LinkFrames frames = arm::link_frames(config.geometry, q);
    std::cout << "angles (deg): " << angles_text(q) << '\n';
    const auto outside = joints_outside_limits(config, q);
    for (const std::string& name : outside) std::cout << "warning: " << name << " is outside its limits\n";
    std::cout << "frame origins (mm):\n";
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const Eigen::Vector3d p = frames[i].translation() / kMm;
        std::cout << "  " << kFrameNames[i] << std::string(12 - kFrameNames[i].size(), ' ')
                  << fmt(p.x()) << ' ' << fmt(p.y()) << ' ' << fmt(p.z()) << '\n';
    }
    std::cout << "grip: " << pose_text(arm::grip_pose(config.geometry, q)) << '\n';
    const arm::Ray ray = arm::sensor_ray(config, q);
    const Eigen::Vector3d o = ray.origin_m / kMm;
    std::cout << "sensor ray: from " << fmt(o.x()) << ' ' << fmt(o.y()) << ' ' << fmt(o.z())
              << " mm along " << fmt(ray.direction.x(), 4) << ' ' << fmt(ray.direction.y(), 4)
              << ' ' << fmt(ray.direction.z(), 4) << '\n';
}

json fk_json(const arm::ArmConfig& config, const arm::JointVector& q) {
    const arm::LinkFrames frames = arm::link_frames(config.geometry, q);
    json out;
    out["angles_deg"] = angles_deg_json(q);
    out["outside_limits"] = joints_outside_limits(config, q);
    out["pulses_us"] = pulses_json(config, q);
    out["frames"] = json::array();
    for (std::size_t i = 0; i < frames.size(); ++i) {
        json rotation = json::array();
        for (int r = 0; r < 3; ++r) {
            rotation.push_back({frames[i].linear()(r, 0), frames[i].linear()(r, 1),
                                frames[i].linear()(r, 2)});
        }
        out["frames"].push_back({{"name", kFrameNames[i]},
                                 {"origin", point_json(frames[i].translation())},
                                 {"rotation", rotation}});
    }
    out["grip"] = pose_json(arm::grip_pose(config.geometry, q));
    const arm::Ray ray = arm::sensor_ray(config, q);
    out["sensor_ray"] = {{"origin", point_json(ray.origin_m)},
                         {"direction", {ray.direction.x(), ray.direction.y(), ray.direction.z()}}};
    return out;
}

json solution_json(const arm::IkSolution& s, bool chosen) {
    return {{"angles_deg", angles_deg_json(s.q)}, {"base_flipped", s.base_flipped},
            {"elbow_up", s.elbow_up},             {"within_limits", s.within_limits},
            {"clears_table", s.clears_table},     {"chosen", chosen}};
}

std::string solution_text(const arm::IkSolution& s, bool chosen) {
    return std::string(chosen ? "* " : "  ") + (s.base_flipped ? "base+180 " : "facing   ") +
           (s.elbow_up ? "elbow up   " : "elbow down ") + angles_text(s.q) +
           (s.within_limits ? "" : " [joint limit]") + (s.clears_table ? "" : " [below table]");
}

Result<arm::Pose> ik_target(const ParsedArgs& args) {
    if (args.positionals.size() != 4 && args.positionals.size() != 5) {
        return make_error("usage", "ik needs x y z (mm), pitch (deg) and optionally roll (deg)");
    }
    const auto v = parse_numbers(args.positionals, "target");
    if (!v.ok()) return v.error();
    arm::Pose pose;
    pose.position_m = Eigen::Vector3d(v->at(0), v->at(1), v->at(2)) * kMm;
    pose.pitch_rad = v->at(3) * kDeg;
    pose.roll_rad = v->size() == 5 ? v->at(4) * kDeg : 0.0;
    return pose;
}

Result<arm::JointVector> ik_current(const ParsedArgs& args) {
    if (!args.has("--from")) return joints_from_deg(std::array{0.0, 90.0, -90.0, 0.0, 0.0});
    const auto v = parse_numbers(args.options.find("--from")->second, "--from");
    if (!v.ok()) return v.error();
    return joints_from_deg(v.value());
}

int report_ik(const arm::ArmConfig& config, const arm::Pose& target,
              const arm::IkCandidates& candidates, int chosen, bool as_json) {
    if (as_json) {
        json out;
        out["target"] = pose_json(target);
        out["solutions"] = json::array();
        for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
            out["solutions"].push_back(solution_json(candidates[i], i == chosen));
        }
        out["chosen"] = chosen;
        out["pulses_us"] = pulses_json(config, candidates[static_cast<std::size_t>(chosen)].q);
        print_json(out);
        return 0;
    }
    std::cout << "target: " << pose_text(target) << "\nsolutions (deg: base shoulder elbow "
              << "wrist wrist_rotate), * = chosen:\n";
    for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
        std::cout << solution_text(candidates[i], i == chosen) << '\n';
    }
    return 0;
}

}  // namespace

int run_fk(Args args) {
    auto prepared = prepare(kFk, args);
    if (const int* status = std::get_if<int>(&prepared)) return *status;
    const ArmInvocation& run = std::get<ArmInvocation>(prepared);
    if (run.args.positionals.size() != arm::kJointCount) {
        return fail(kFk, run.json, make_error("usage", "fk needs 5 joint angles in degrees"));
    }
    const auto deg = parse_numbers(run.args.positionals, "angle");
    if (!deg.ok()) return fail(kFk, run.json, deg.error());
    const arm::JointVector q = joints_from_deg(deg.value());
    if (run.json) {
        print_json(fk_json(run.config, q));
    } else {
        print_fk_text(run.config, q);
    }
    return 0;
}

int run_ik(Args args) {
    auto prepared = prepare(kIk, args);
    if (const int* status = std::get_if<int>(&prepared)) return *status;
    const ArmInvocation& run = std::get<ArmInvocation>(prepared);
    const auto target = ik_target(run.args);
    if (!target.ok()) return fail(kIk, run.json, target.error());
    const auto current = ik_current(run.args);
    if (!current.ok()) return fail(kIk, run.json, current.error());
    const auto candidates = arm::ik_candidates(run.config, target.value());
    if (!candidates.ok()) return fail(kIk, run.json, candidates.error());
    const auto chosen = arm::choose_solution(candidates.value(), current.value());
    if (!chosen.ok()) {
        if (!run.json) {
            for (const arm::IkSolution& s : candidates.value()) {
                std::cerr << solution_text(s, false) << '\n';
            }
        }
        return fail(kIk, run.json, chosen.error());
    }
    return report_ik(run.config, target.value(), candidates.value(), chosen.value(), run.json);
}

}  // namespace armd::app
