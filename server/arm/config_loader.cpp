#include "arm/config_loader.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include "common/units.hpp"

namespace armd::arm {

namespace {

using nlohmann::json;

constexpr double kGram = 1e-3;
constexpr double kMilliamp = 1e-3;
constexpr double kKgCm = 9.80665 * 0.01;   // one kg·cm in N·m
// The firmware refuses channel limits outside this (docs/protocol.md, $L).
constexpr double kWireMinUs = 500.0;
constexpr double kWireMaxUs = 2500.0;

// Thrown inside the parser only, turned into an Error at the boundary: validation is a long chain
// of checks, and each would otherwise need its own early return.
struct Invalid {
    std::string message;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw Invalid{path + " " + what};
}

void require(bool ok, const std::string& path, const std::string& what) {
    if (!ok) fail(path, what);
}

std::string child(const std::string& path, std::string_view key) {
    return path + "." + std::string(key);
}

std::string element(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
}

void check_keys(const json& object, const std::string& path,
                std::initializer_list<std::string_view> allowed) {
    require(object.is_object(), path, "must be an object");
    for (const auto& [name, value] : object.items()) {
        bool known = false;
        for (std::string_view k : allowed) known = known || name == k;
        require(known, child(path, name), "is not a known field");
    }
}

const json& object_at(const json& parent, const std::string& path, std::string_view key,
                      std::initializer_list<std::string_view> allowed) {
    const std::string here = child(path, key);
    const auto it = parent.find(key);
    require(it != parent.end(), here, "is missing");
    check_keys(*it, here, allowed);
    return *it;
}

const json& value_at(const json& parent, const std::string& path, std::string_view key) {
    const auto it = parent.find(key);
    require(it != parent.end(), child(path, key), "is missing");
    return *it;
}

double number(const json& parent, const std::string& path, std::string_view key) {
    const json& v = value_at(parent, path, key);
    require(v.is_number() && std::isfinite(v.get<double>()), child(path, key),
            "must be a number");
    return v.get<double>();
}

double positive(const json& parent, const std::string& path, std::string_view key) {
    const double v = number(parent, path, key);
    require(v > 0.0, child(path, key), "must be > 0");
    return v;
}

double non_negative(const json& parent, const std::string& path, std::string_view key) {
    const double v = number(parent, path, key);
    require(v >= 0.0, child(path, key), "must be >= 0");
    return v;
}

int integer(const json& parent, const std::string& path, std::string_view key, int lo, int hi) {
    const json& v = value_at(parent, path, key);
    require(v.is_number_integer(), child(path, key), "must be an integer");
    const auto i = v.get<long long>();
    require(i >= lo && i <= hi, child(path, key),
            "must be in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(i);
}

std::string text(const json& parent, const std::string& path, std::string_view key) {
    const json& v = value_at(parent, path, key);
    require(v.is_string() && !v.get<std::string>().empty(), child(path, key),
            "must be a non-empty string");
    return v.get<std::string>();
}

Eigen::Vector3d vector3(const json& parent, const std::string& path, std::string_view key) {
    const json& v = value_at(parent, path, key);
    require(v.is_array() && v.size() == 3, child(path, key), "must be an array of 3 numbers");
    Eigen::Vector3d out;
    for (std::size_t i = 0; i < 3; ++i) {
        require(v[i].is_number(), element(child(path, key), i), "must be a number");
        out[static_cast<Eigen::Index>(i)] = v[i].get<double>();
    }
    return out;
}

Geometry read_geometry(const json& arm, const std::string& path) {
    const json& g = object_at(arm, path, "geometry",
                              {"base_height_mm", "upper_arm_mm", "forearm_mm", "tool_mm",
                               "table_z_mm"});
    const std::string here = child(path, "geometry");
    Geometry out;
    out.base_height_m = positive(g, here, "base_height_mm") * kMm;
    out.upper_arm_m = positive(g, here, "upper_arm_mm") * kMm;
    out.forearm_m = positive(g, here, "forearm_mm") * kMm;
    out.tool_m = positive(g, here, "tool_mm") * kMm;
    out.table_z_m = number(g, here, "table_z_mm") * kMm;
    require(out.table_z_m < out.base_height_m, child(here, "table_z_mm"),
            "must be below the shoulder axis (base_height_mm)");
    return out;
}

ServoSpec read_servo(const json& parent, const std::string& path) {
    const json& s = object_at(parent, path, "servo",
                              {"model", "torque_kgcm", "speed_s_per_60deg", "moving_current_ma"});
    const std::string here = child(path, "servo");
    ServoSpec out;
    out.model = text(s, here, "model");
    out.rated_torque_nm = positive(s, here, "torque_kgcm") * kKgCm;
    out.seconds_per_60deg = positive(s, here, "speed_s_per_60deg");
    out.moving_current_a = non_negative(s, here, "moving_current_ma") * kMilliamp;
    return out;
}

void check_pulse_range(double min_us, double max_us, const std::string& path) {
    require(min_us >= kWireMinUs, child(path, "min_us"), "must be >= 500 (the firmware's range)");
    require(max_us <= kWireMaxUs, child(path, "max_us"), "must be <= 2500 (the firmware's range)");
    require(min_us < max_us, child(path, "min_us"), "must be < max_us");
}

ServoCalibration read_calibration(const json& joint, const std::string& path) {
    const json& c = object_at(joint, path, "calibration",
                              {"neutral_us", "neutral_deg", "us_per_deg", "direction", "min_us",
                               "max_us"});
    const std::string here = child(path, "calibration");
    ServoCalibration out;
    out.neutral_us = positive(c, here, "neutral_us");
    out.neutral_rad = number(c, here, "neutral_deg") * kDeg;
    out.us_per_rad = positive(c, here, "us_per_deg") / kDeg;
    out.direction = integer(c, here, "direction", -1, 1);
    require(out.direction != 0, child(here, "direction"), "must be 1 or -1");
    out.min_us = number(c, here, "min_us");
    out.max_us = number(c, here, "max_us");
    check_pulse_range(out.min_us, out.max_us, here);
    require(out.accepts(out.neutral_us), child(here, "neutral_us"), "must lie in min_us..max_us");
    return out;
}

JointLimits read_limits(const json& joint, const std::string& path) {
    const json& l = object_at(joint, path, "limits", {"min_deg", "max_deg"});
    const std::string here = child(path, "limits");
    JointLimits out{number(l, here, "min_deg") * kDeg, number(l, here, "max_deg") * kDeg};
    require(out.min_rad >= -std::numbers::pi, child(here, "min_deg"), "must be >= -180");
    require(out.max_rad <= std::numbers::pi, child(here, "max_deg"), "must be <= 180");
    require(out.min_rad < out.max_rad, child(here, "min_deg"), "must be < max_deg");
    return out;
}

// Each angle limit must have a pulse the servo accepts, or the joint could be asked for an angle
// it cannot be driven to.
void check_limits_drivable(const JointConfig& j, const std::string& path) {
    for (const auto& [angle, key] : {std::pair{j.limits.min_rad, "min_deg"},
                                     std::pair{j.limits.max_rad, "max_deg"}}) {
        const auto pulse = pulse_for_angle(j.calibration, angle);
        require(pulse.ok(), child(child(path, "limits"), key),
                "maps outside calibration.min_us..max_us");
    }
}

std::vector<PointMass> read_masses(const json& parent, const std::string& path,
                                   double max_distance_m) {
    const std::string here = child(path, "masses");
    const json& list = value_at(parent, path, "masses");
    require(list.is_array(), here, "must be an array");
    std::vector<PointMass> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string at = element(here, i);
        check_keys(list[i], at, {"name", "mass_g", "distance_mm"});
        PointMass m{text(list[i], at, "name"), positive(list[i], at, "mass_g") * kGram,
                    non_negative(list[i], at, "distance_mm") * kMm};
        require(m.distance_m <= max_distance_m + 1e-12, child(at, "distance_mm"),
                "must not exceed the link's length");
        out.push_back(std::move(m));
    }
    return out;
}

// How far along each link a mass may sit (see PointMass).
double link_length(const Geometry& g, int joint) {
    switch (static_cast<JointId>(joint)) {
        case JointId::base: return g.base_height_m - g.table_z_m;
        case JointId::shoulder: return g.upper_arm_m;
        case JointId::elbow: return g.forearm_m;
        default: return g.tool_m;
    }
}

JointConfig read_joint(const json& j, const std::string& path, int index, const Geometry& g) {
    check_keys(j, path, {"name", "channel", "pin", "servo", "limits", "calibration", "masses"});
    JointConfig out;
    out.name = text(j, path, "name");
    require(out.name == kJointNames[static_cast<std::size_t>(index)], child(path, "name"),
            "must be \"" + std::string(kJointNames[static_cast<std::size_t>(index)]) +
                "\" (joints are listed base to wrist_rotate)");
    out.channel = integer(j, path, "channel", 0, kChannelCount - 1);
    out.pin = integer(j, path, "pin", 0, 19);
    out.servo = read_servo(j, path);
    out.limits = read_limits(j, path);
    out.calibration = read_calibration(j, path);
    check_limits_drivable(out, path);
    out.masses = read_masses(j, path, link_length(g, index));
    return out;
}

GripperConfig read_gripper(const json& arm, const std::string& path, const Geometry& g) {
    const json& gr = object_at(arm, path, "gripper",
                               {"channel", "pin", "servo", "open_us", "closed_us",
                                "open_width_mm", "closed_width_mm", "min_us", "max_us",
                                "masses"});
    const std::string here = child(path, "gripper");
    GripperConfig out;
    out.channel = integer(gr, here, "channel", 0, kChannelCount - 1);
    out.pin = integer(gr, here, "pin", 0, 19);
    out.servo = read_servo(gr, here);
    GripperCalibration& c = out.calibration;
    c.min_us = number(gr, here, "min_us");
    c.max_us = number(gr, here, "max_us");
    check_pulse_range(c.min_us, c.max_us, here);
    c.open_us = number(gr, here, "open_us");
    c.closed_us = number(gr, here, "closed_us");
    require(c.open_us >= c.min_us && c.open_us <= c.max_us, child(here, "open_us"),
            "must lie in min_us..max_us");
    require(c.closed_us >= c.min_us && c.closed_us <= c.max_us, child(here, "closed_us"),
            "must lie in min_us..max_us");
    require(c.open_us != c.closed_us, child(here, "open_us"), "must differ from closed_us");
    c.open_width_m = positive(gr, here, "open_width_mm") * kMm;
    c.closed_width_m = non_negative(gr, here, "closed_width_mm") * kMm;
    require(c.closed_width_m < c.open_width_m, child(here, "closed_width_mm"),
            "must be < open_width_mm");
    out.masses = read_masses(gr, here, g.tool_m);
    return out;
}

SensorMount read_sensor_mount(const json& arm, const std::string& path) {
    const json& s = object_at(arm, path, "sensor_mount", {"origin_mm", "direction"});
    const std::string here = child(path, "sensor_mount");
    SensorMount out;
    out.origin_m = vector3(s, here, "origin_mm") * kMm;
    const Eigen::Vector3d d = vector3(s, here, "direction");
    require(d.norm() > 1e-9, child(here, "direction"), "must not be the zero vector");
    out.direction = d.normalized();
    return out;
}

void check_wiring(const ArmConfig& arm, const std::string& path) {
    std::set<int> channels{arm.gripper.channel};
    std::set<int> pins{arm.gripper.pin};
    for (std::size_t i = 0; i < arm.joints.size(); ++i) {
        const std::string at = element(child(path, "joints"), i);
        require(channels.insert(arm.joints[i].channel).second, child(at, "channel"),
                "is used twice");
        require(pins.insert(arm.joints[i].pin).second, child(at, "pin"), "is used twice");
    }
}

ArmConfig read_arm(const json& root) {
    require(root.is_object(), "(document)", "must be a JSON object");
    const std::string path = "arm";
    const auto found = root.find("arm");
    require(found != root.end(), path, "is missing");
    const json& arm = *found;
    check_keys(arm, path, {"name", "geometry", "joints", "gripper", "supply", "sensor_mount"});
    ArmConfig out;
    out.name = text(arm, path, "name");
    out.geometry = read_geometry(arm, path);
    const json& joints = value_at(arm, path, "joints");
    require(joints.is_array() && joints.size() == kJointCount, child(path, "joints"),
            "must be an array of 5 joints");
    for (std::size_t i = 0; i < out.joints.size(); ++i) {
        out.joints[i] = read_joint(joints[i], element(child(path, "joints"), i),
                                   static_cast<int>(i), out.geometry);
    }
    out.gripper = read_gripper(arm, path, out.geometry);
    const json& supply = object_at(arm, path, "supply", {"budget_ma"});
    out.supply.budget_a = positive(supply, child(path, "supply"), "budget_ma") * kMilliamp;
    out.sensor_mount = read_sensor_mount(arm, path);
    check_wiring(out, path);
    return out;
}

}  // namespace

Result<ArmConfig> parse_arm_config(std::string_view json_text) {
    const json root = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded()) {
        return make_error("config_syntax", "the config is not valid JSON");
    }
    try {
        return read_arm(root);
    } catch (const Invalid& invalid) {
        return make_error("invalid_config", invalid.message);
    }
}

Result<ArmConfig> load_arm_config(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) {
        return make_error("config_unreadable", "cannot read config file " + file.string());
    }
    std::ostringstream text;
    text << in.rdbuf();
    auto parsed = parse_arm_config(text.str());
    if (!parsed.ok()) {
        return make_error(parsed.error().code, file.string() + ": " + parsed.error().message);
    }
    return parsed;
}

}  // namespace armd::arm
