#include <algorithm>
#include "sorting/taught_poses.hpp"

#include <cmath>

#include "common/units.hpp"
#include "sorting/config_fields.hpp"

namespace armd::sorting {
namespace {

double rounded(double v, double step) { return std::round(v / step) * step; }

Result<TaughtPose> parse_pose(const nlohmann::json& j, const std::string& path, const arm::ArmConfig& arm,
                              bool is_area) {
    if (auto keys = is_area ? fields::only_keys(j, path, {"joints_deg", "gripper_mm", "grid"})
                            : fields::only_keys(j, path, {"joints_deg", "gripper_mm"});
        !keys)
        return keys.error();
    const auto& joints = j.contains("joints_deg") ? j.at("joints_deg") : nlohmann::json();
    if (!joints.is_array() || joints.size() != arm::kJointCount)
        return fields::invalid(path + ".joints_deg", "must be an array of 5 angles");
    TaughtPose pose;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const std::string field = path + ".joints_deg[" + std::to_string(i) + "]";
        const auto& v = joints.at(static_cast<std::size_t>(i));
        if (!v.is_number()) return fields::invalid(field, "must be a number");
        pose.q[i] = v.get<double>() * kDeg;
        const auto& limits = arm.joints[static_cast<std::size_t>(i)].limits;
        if (!limits.contains(pose.q[i], 1e-6))
            return fields::invalid(field, "outside the " + arm.joints[static_cast<std::size_t>(i)].name +
                                              " joint's limits");
    }
    const auto& cal = arm.gripper.calibration;
    const double lo = std::min(cal.closed_width_m, cal.open_width_m);
    const double hi = std::max(cal.closed_width_m, cal.open_width_m);
    auto width = fields::number(j, path, "gripper_mm", hi * 1000, lo * 1000, hi * 1000);
    if (!width) return width.error();
    pose.gripper_width_m = *width / 1000;
    return pose;
}

Result<SlotGrid> parse_grid(const nlohmann::json& j, const std::string& path) {
    if (auto keys = fields::only_keys(j, path, {"rows", "cols", "pitch_mm"}); !keys) return keys.error();
    SlotGrid grid;
    auto rows = fields::integer(j, path, "rows", 0, 1, 20);
    if (!rows) return rows.error();
    auto cols = fields::integer(j, path, "cols", 0, 1, 20);
    if (!cols) return cols.error();
    if (!j.contains("rows") || !j.contains("cols")) return fields::invalid(path, "needs rows and cols");
    const auto& pitch = j.contains("pitch_mm") ? j.at("pitch_mm") : nlohmann::json();
    if (!pitch.is_array() || pitch.size() != 2 || !pitch[0].is_number() || !pitch[1].is_number())
        return fields::invalid(path + ".pitch_mm", "must be [x, y] in mm");
    grid.rows = *rows;
    grid.cols = *cols;
    grid.pitch_m = {pitch[0].get<double>() / 1000, pitch[1].get<double>() / 1000};
    return grid;
}

nlohmann::ordered_json pose_json(const TaughtPose& pose) {
    nlohmann::ordered_json joints = nlohmann::ordered_json::array();
    for (int i = 0; i < arm::kJointCount; ++i) joints.push_back(rounded(pose.q[i] / kDeg, 0.001));
    return {{"joints_deg", joints}, {"gripper_mm", rounded(pose.gripper_width_m * 1000, 0.01)}};
}

}  // namespace

TaughtPose* find_pose(TaughtPoses& poses, std::string_view name) {
    if (name == "start") return &poses.start;
    if (name == "measure") return &poses.measure;
    if (name == "bucket") return &poses.bucket;
    if (name == "bucket_left") return &poses.bucket_left;
    if (name == "bucket_right") return &poses.bucket_right;
    if (name == "area_short") return &poses.area_short.slot0;
    if (name == "area_tall") return &poses.area_tall.slot0;
    return nullptr;
}

const TaughtPose* find_pose(const TaughtPoses& poses, std::string_view name) {
    return find_pose(const_cast<TaughtPoses&>(poses), name);
}

Result<TaughtPoses> parse_poses(const nlohmann::json& section, const arm::ArmConfig& arm) {
    if (!section.is_object()) return fields::invalid("poses", "must be an object");
    if (auto keys = fields::only_keys(section, "poses", {"start", "measure", "bucket", "bucket_left", "bucket_right",
                                                         "area_short", "area_tall"});
        !keys)
        return keys.error();
    TaughtPoses poses;
    for (const std::string_view name : kPoseNames) {
        const std::string path = "poses." + std::string(name);
        if (!section.contains(name)) return fields::invalid(path, "missing");
        const auto& j = section.at(std::string(name));
        const bool is_area = name.starts_with("area_");
        auto pose = parse_pose(j, path, arm, is_area);
        if (!pose) return pose.error();
        *find_pose(poses, name) = *pose;
        if (!is_area) continue;
        if (!j.contains("grid")) return fields::invalid(path + ".grid", "missing");
        auto grid = parse_grid(j.at("grid"), path + ".grid");
        if (!grid) return grid.error();
        (name == "area_short" ? poses.area_short : poses.area_tall).grid = *grid;
    }
    return poses;
}

nlohmann::ordered_json poses_to_json(const TaughtPoses& poses) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const std::string_view name : kPoseNames) {
        auto j = pose_json(*find_pose(poses, name));
        if (name.starts_with("area_")) {
            const SlotGrid& g = (name == "area_short" ? poses.area_short : poses.area_tall).grid;
            j["grid"] = {{"rows", g.rows},
                         {"cols", g.cols},
                         {"pitch_mm", {rounded(g.pitch_m.x() * 1000, 0.01), rounded(g.pitch_m.y() * 1000, 0.01)}}};
        }
        out[std::string(name)] = j;
    }
    return out;
}

}  // namespace armd::sorting
