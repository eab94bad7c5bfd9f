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

// The joint a record names, by its index.
Result<int> record_joint(const json& j, std::string& name, const std::string& path) {
    name = j.contains("joint") && j.at("joint").is_string() ? j.at("joint").get<std::string>() : "";
    const int joint = joint_index(name);
    if (joint < 0) return invalid(path + ".joint", "is not one of the arm's joints");
    return joint;
}

Result<CalibrationRecord> parse_record(const json& j, const arm::ArmConfig& nominal, int previous,
                                       const std::string& path) {
    auto stamp = record_stamp(j, previous, kSection, path);
    if (!stamp) return stamp.error();
    CalibrationRecord r;
    r.version = stamp->version;
    r.at = stamp->at;
    auto found = record_joint(j, r.joint, path);
    if (!found) return found.error();
    const int joint = *found;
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

Result<PulseRange> parse_range(const json& j, const arm::ServoCalibration& nominal, const std::string& path) {
    auto lo = number(j, "min_us", path);
    if (!lo) return lo.error();
    auto hi = number(j, "max_us", path);
    if (!hi) return hi.error();
    if (!nominal.accepts(*lo)) return invalid(path + ".min_us", "must lie in the joint's min_us..max_us");
    if (!nominal.accepts(*hi)) return invalid(path + ".max_us", "must lie in the joint's min_us..max_us");
    if (*lo >= *hi) return invalid(path + ".min_us", "must be below max_us");
    return PulseRange{*lo, *hi};
}

Result<EndRecord> parse_end_record(const json& j, const arm::ArmConfig& nominal, int previous, const std::string& path) {
    auto stamp = record_stamp(j, previous, kSection, path);
    if (!stamp) return stamp.error();
    EndRecord r;
    r.version = stamp->version;
    r.at = stamp->at;
    auto found = record_joint(j, r.joint, path);
    if (!found) return found.error();
    const int joint = *found;
    const std::string end = j.contains("end") && j.at("end").is_string() ? j.at("end").get<std::string>() : "";
    if (end != "min" && end != "max") return invalid(path + ".end", "must be \"min\" or \"max\"");
    r.end = end == "min" ? End::min : End::max;
    auto stop = number(j, "stop_us", path);
    if (!stop) return stop.error();
    r.stop_us = *stop;
    const auto& nominal_cal = nominal.joints[static_cast<std::size_t>(joint)].calibration;
    for (auto [key, target] : {std::pair{"before", &r.before}, std::pair{"after", &r.after}}) {
        auto range = parse_range(j.contains(key) ? j.at(key) : json(), nominal_cal, path + "." + key);
        if (!range) return range.error();
        *target = *range;
    }
    return r;
}

ordered_json mapping_json(const ServoMapping& m) {
    return {{"neutral_us", m.neutral_us}, {"us_per_deg", m.us_per_rad * kDeg}, {"direction", m.direction}};
}

// A section's member: an object of one entry per joint, each parsed against that joint.
template <typename T, typename Parse>
Status parse_by_joint(const json& s, const char* key, const arm::ArmConfig& nominal, std::map<std::string, T>& out,
                      Parse parse) {
    const json entries = s.value(key, json::object());
    if (!entries.is_object()) return invalid(key, "must be an object");
    for (const auto& [name, value] : entries.items()) {
        const std::string path = std::string(key) + "." + name;
        const int joint = joint_index(name);
        if (joint < 0) return invalid(path, "is not one of the arm's joints");
        auto parsed = parse(value, nominal.joints[static_cast<std::size_t>(joint)].calibration, path);
        if (!parsed) return parsed.error();
        out[name] = *parsed;
    }
    return Ok{};
}

// A history: an array of records, each version above the one before it.
template <typename T, typename Parse>
Status parse_history(const json& s, const char* key, const arm::ArmConfig& nominal, std::vector<T>& out, Parse parse) {
    const json records = s.value(key, json::array());
    if (!records.is_array()) return invalid(key, "must be an array");
    for (std::size_t i = 0; i < records.size(); ++i) {
        const int previous = out.empty() ? 0 : out.back().version;
        auto record = parse(records[i], nominal, previous, std::string(key) + "[" + std::to_string(i) + "]");
        if (!record) return record.error();
        out.push_back(*record);
    }
    return Ok{};
}

// In the arm's joint order, not the map's alphabetical one.
template <typename T, typename ToJson>
ordered_json by_joint_json(const std::map<std::string, T>& entries, ToJson to_json) {
    ordered_json out = ordered_json::object();
    for (const auto name : arm::kJointNames) {
        const auto it = entries.find(std::string(name));
        if (it != entries.end()) out[std::string(name)] = to_json(it->second);
    }
    return out;
}

}  // namespace

const char* end_name(End end) { return end == End::min ? "min" : "max"; }

ordered_json range_json(const PulseRange& r) { return {{"min_us", r.min_us}, {"max_us", r.max_us}}; }

ordered_json end_record_json(const EndRecord& r) {
    return {{"version", r.version}, {"at", iso_text(r.at)},          {"joint", r.joint},
            {"end", end_name(r.end)}, {"stop_us", r.stop_us},         {"before", range_json(r.before)},
            {"after", range_json(r.after)}};
}

ServoMapping mapping_of(const arm::ServoCalibration& c) { return {c.neutral_us, c.us_per_rad, c.direction}; }

Result<ServoCalibrationSection> parse_servo_calibration(const json& document, const arm::ArmConfig& nominal) {
    ServoCalibrationSection section;
    if (!document.is_object() || !document.contains(kSection)) return section;
    const json& s = document.at(kSection);
    if (!s.is_object()) return invalid("", "must be an object");
    for (const auto& [key, value] : s.items()) {
        if (key != "servos" && key != "ranges" && key != "history" && key != "end_history")
            return invalid(key, "is not a known field");
    }
    if (auto parsed = parse_by_joint(s, "servos", nominal, section.servos, parse_mapping); !parsed) return parsed.error();
    if (auto parsed = parse_by_joint(s, "ranges", nominal, section.ranges, parse_range); !parsed) return parsed.error();
    if (auto parsed = parse_history(s, "history", nominal, section.history, parse_record); !parsed) return parsed.error();
    if (auto parsed = parse_history(s, "end_history", nominal, section.end_history, parse_end_record); !parsed)
        return parsed.error();
    return section;
}

arm::ArmConfig calibrated_arm(arm::ArmConfig nominal, const ServoCalibrationSection& section) {
    for (auto& joint : nominal.joints) {
        auto& cal = joint.calibration;
        if (const auto it = section.servos.find(joint.name); it != section.servos.end()) {
            cal.neutral_us = it->second.neutral_us;
            cal.us_per_rad = it->second.us_per_rad;
            cal.direction = it->second.direction;
        }
        const auto it = section.ranges.find(joint.name);
        if (it == section.ranges.end()) continue;
        cal.min_us = it->second.min_us;
        cal.max_us = it->second.max_us;
        // Through the mapping in effect: a later fit moves the angles, never the pulses. Both
        // bounds lie in the range they bound, so neither conversion can be refused.
        const double a = arm::angle_for_pulse(cal, cal.min_us).value();
        const double b = arm::angle_for_pulse(cal, cal.max_us).value();
        joint.limits.min_rad = std::max(joint.limits.min_rad, std::min(a, b));
        joint.limits.max_rad = std::min(joint.limits.max_rad, std::max(a, b));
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
    ordered_json history = ordered_json::array();
    for (const auto& r : section.history) history.push_back(record_json(r));
    ordered_json ends = ordered_json::array();
    for (const auto& r : section.end_history) ends.push_back(end_record_json(r));
    return {{"servos", by_joint_json(section.servos, mapping_json)},
            {"ranges", by_joint_json(section.ranges, range_json)},
            {"history", history},
            {"end_history", ends}};
}

Status save_servo_calibration(const std::filesystem::path& file, const ServoCalibrationSection& section) {
    return save_section(file, kSection, servo_calibration_json(section));
}

}  // namespace armd::calibration
