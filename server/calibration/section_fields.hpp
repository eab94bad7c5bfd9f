#pragma once
// Reading a calibration section's fields: every refusal is "invalid_config" and names the field
// by its path in the config file ("servo_calibration.history[2].at").
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "common/result.hpp"
#include "common/time_text.hpp"

namespace armd::calibration {

inline Error invalid_field(const std::string& section, const std::string& path, const std::string& why) {
    return make_error("invalid_config", section + "." + path + ": " + why);
}

inline Result<double> number_field(const nlohmann::json& object, const char* key, const std::string& section,
                                   const std::string& path) {
    if (!object.is_object() || !object.contains(key) || !object.at(key).is_number())
        return invalid_field(section, path + "." + key, "must be a number");
    return object.at(key).get<double>();
}

inline Result<UtcTime> time_field(const nlohmann::json& object, const std::string& section, const std::string& path) {
    const auto at = object.contains("at") && object.at("at").is_string()
                        ? parse_iso(object.at("at").get<std::string>())
                        : std::nullopt;
    if (!at) return invalid_field(section, path + ".at", "must be an ISO 8601 UTC time");
    return *at;
}

inline Result<int> version_field(const nlohmann::json& object, int previous, const std::string& section,
                                 const std::string& path) {
    if (!object.contains("version") || !object.at("version").is_number_integer())
        return invalid_field(section, path + ".version", "must be an integer");
    const int version = object.at("version").get<int>();
    if (version <= previous) return invalid_field(section, path + ".version", "must be above the one before it");
    return version;
}

struct RecordStamp {
    int version = 0;
    UtcTime at;
};

// What every history record starts with: an object, its version (above `previous`) and date.
inline Result<RecordStamp> record_stamp(const nlohmann::json& object, int previous, const std::string& section,
                                        const std::string& path) {
    if (!object.is_object()) return invalid_field(section, path, "must be an object");
    auto version = version_field(object, previous, section, path);
    if (!version) return version.error();
    auto at = time_field(object, section, path);
    if (!at) return at.error();
    return RecordStamp{*version, *at};
}

}  // namespace armd::calibration
