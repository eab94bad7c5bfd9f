#include "calibration/calibration_section.hpp"

#include <algorithm>

#include "arm/joint.hpp"
#include "calibration/section_fields.hpp"
#include "common/config_file.hpp"
#include "common/units.hpp"

namespace armd::calibration {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kSection = "servo_calibration";

Error invalid(const std::string& path, const std::string& why) { return invalid_field(kSection, path, why); }

int joint_index(const std::string& name) {
    const auto it = std::find(arm::kJointNames.begin(), arm::kJointNames.end(), name);
    return it == arm::kJointNames.end() ? -1 : static_cast<int>(it - arm::kJointNames.begin());
}

Result<double> number(const json& object, const char* key, const std::string& path) {
    return number_field(object, key, kSection, path);
}

Result<ServoMapping> parse_mapping(const json& j, const arm::ServoCalibration& nominal, const std::string& path) {
    auto neutral = number(j, "neutral_us", path);
    if (!neutral) return neutral.error();
    auto scale = number(j, "us_per_deg", path);
    if (!scale) return scale.error();
    auto direction = number(j, "direction", path);
    if (!direction) return direction.error();
    if (!nominal.accepts(*neutral)) return invalid(path + ".neutral_us", "must lie in the joint's min_us..max_us");
    if (*scale <= 0) return invalid(path + ".us_per_deg", "must be > 0");
    if (*direction != 1 && *direction != -1) return invalid(path + ".direction", "must be 1 or -1");
    return ServoMapping{*neutral, *scale / kDeg, static_cast<int>(*direction)};
}

Result<ReferencePoint> parse_reference(const json& j, const std::string& path) {
    auto angle = number(j, "angle_deg", path);
    if (!angle) return angle.error();
    auto pulse = number(j, "pulse_us", path);
    if (!pulse) return pulse.error();
    return ReferencePoint{*angle * kDeg, *pulse};
}

Result<CalibrationRecord> parse_record(const json& j, const arm::ArmConfig& nominal, int previous,
                                       const std::string& path) {
    if (!j.is_object()) return invalid(path, "must be an object");
    CalibrationRecord r;
    auto version = version_field(j, previous, kSection, path);
    if (!version) return version.error();
    r.version = *version;
    auto at = time_field(j, kSection, path);
    if (!at) return at.error();
    r.at = *at;
    r.joint = j.contains("joint") && j.at("joint").is_string() ? j.at("joint").get<std::string>() : "";
    const int joint = joint_index(r.joint);
    if (joint < 0) return invalid(path + ".joint", "is not one of the arm's joints");
    const auto& refs = j.contains("references") ? j.at("references") : json();
    if (!refs.is_array() || refs.size() != 2) return invalid(path + ".references", "must be two references");
    for (std::size_t i = 0; i < 2; ++i) {
        auto ref = parse_reference(refs[i], path + ".references[" + std::to_string(i) + "]");
        if (!ref) return ref.error();
        r.references[i] = *ref;
    }
    const auto& nominal_cal = nominal.joints[static_cast<std::size_t>(joint)].calibration;
    for (auto [key, target] : {std::pair{"before", &r.before}, std::pair{"after", &r.after}}) {
        auto mapping = parse_mapping(j.contains(key) ? j.at(key) : json(), nominal_cal, path + "." + key);
        if (!mapping) return mapping.error();
        *target = *mapping;
    }
    return r;
}

ordered_json mapping_json(const ServoMapping& m) {
    return {{"neutral_us", m.neutral_us}, {"us_per_deg", m.us_per_rad * kDeg}, {"direction", m.direction}};
}

}  // namespace

ServoMapping mapping_of(const arm::ServoCalibration& c) { return {c.neutral_us, c.us_per_rad, c.direction}; }

Result<ServoCalibrationSection> parse_servo_calibration(const json& document, const arm::ArmConfig& nominal) {
    ServoCalibrationSection section;
    if (!document.is_object() || !document.contains(kSection)) return section;
    const json& s = document.at(kSection);
    if (!s.is_object()) return invalid("", "must be an object");
    for (const auto& [key, value] : s.items()) {
        if (key != "servos" && key != "history") return invalid(key, "is not a known field");
    }
    const json servos = s.value("servos", json::object());
    if (!servos.is_object()) return invalid("servos", "must be an object");
    for (const auto& [name, value] : servos.items()) {
        const int joint = joint_index(name);
        if (joint < 0) return invalid("servos." + name, "is not one of the arm's joints");
        auto mapping = parse_mapping(value, nominal.joints[static_cast<std::size_t>(joint)].calibration, "servos." + name);
        if (!mapping) return mapping.error();
        section.servos[name] = *mapping;
    }
    const json history = s.value("history", json::array());
    if (!history.is_array()) return invalid("history", "must be an array");
    for (std::size_t i = 0; i < history.size(); ++i) {
        auto record = parse_record(history[i], nominal, section.latest_version(), "history[" + std::to_string(i) + "]");
        if (!record) return record.error();
        section.history.push_back(*record);
    }
    return section;
}

arm::ArmConfig calibrated_arm(arm::ArmConfig nominal, const ServoCalibrationSection& section) {
    for (auto& joint : nominal.joints) {
        const auto it = section.servos.find(joint.name);
        if (it == section.servos.end()) continue;
        joint.calibration.neutral_us = it->second.neutral_us;
        joint.calibration.us_per_rad = it->second.us_per_rad;
        joint.calibration.direction = it->second.direction;
    }
    return nominal;
}

ordered_json record_json(const CalibrationRecord& r) {
    ordered_json refs = ordered_json::array();
    for (const auto& ref : r.references) refs.push_back({{"angle_deg", ref.angle_rad / kDeg}, {"pulse_us", ref.pulse_us}});
    return {{"version", r.version}, {"at", iso_text(r.at)},       {"joint", r.joint},
            {"references", refs},   {"before", mapping_json(r.before)}, {"after", mapping_json(r.after)}};
}

ordered_json servo_calibration_json(const ServoCalibrationSection& section) {
    ordered_json servos = ordered_json::object();
    // In the arm's joint order, not the map's alphabetical one.
    for (const auto name : arm::kJointNames) {
        const auto it = section.servos.find(std::string(name));
        if (it != section.servos.end()) servos[std::string(name)] = mapping_json(it->second);
    }
    ordered_json history = ordered_json::array();
    for (const auto& r : section.history) history.push_back(record_json(r));
    return {{"servos", servos}, {"history", history}};
}

Status save_servo_calibration(const std::filesystem::path& file, const ServoCalibrationSection& section) {
    return save_section(file, kSection, servo_calibration_json(section));
}

}  // namespace armd::calibration
