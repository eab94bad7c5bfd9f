#include "calibration/sensor_calibration_section.hpp"

#include <cmath>

#include "calibration/section_fields.hpp"
#include "common/config_file.hpp"

namespace armd::calibration {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kSection = "sensor_calibration";

Error invalid(const std::string& path, const std::string& why) { return invalid_field(kSection, path, why); }

// Divided, not multiplied back, so 0.94 is written as 0.94 and not 0.9400000000000001.
double rounded(double value, int decimals) {
    const double scale = std::pow(10.0, decimals);
    return std::round(value * scale) / scale;
}

json nullable_mm(const std::optional<double>& m) { return m ? json(rounded(*m * 1000, 2)) : json(nullptr); }

std::optional<double> optional_mm(const json& j, const char* key) {
    if (!j.contains(key) || !j.at(key).is_number()) return std::nullopt;
    return j.at(key).get<double>() / 1000;
}

Result<sensor::FittedPoint> parse_point(const json& j, const std::string& path) {
    auto distance = number_field(j, "distance_mm", kSection, path);
    if (!distance) return distance.error();
    auto volts = number_field(j, "volts", kSection, path);
    if (!volts) return volts.error();
    sensor::FittedPoint p{{*distance / 1000, *volts}, false, 0.0, std::nullopt};
    p.fitted = j.value("fitted", false);
    p.residual_v = j.value("residual_v", 0.0);
    p.error_m = optional_mm(j, "error_mm");
    return p;
}

Result<SweepRecord> parse_record(const json& j, int previous, const std::string& path) {
    auto stamp = record_stamp(j, previous, kSection, path);
    if (!stamp) return stamp.error();
    SweepRecord r{.version = stamp->version, .at = stamp->at, .fit = {}, .arm_time_s = 0.0};
    for (auto [key, target] : {std::pair{"gain", &r.fit.gain}, std::pair{"offset_v", &r.fit.offset_v}}) {
        auto value = number_field(j, key, kSection, path);
        if (!value) return value.error();
        *target = *value;
    }
    r.fit.fold_m = optional_mm(j, "fold_mm");
    r.fit.rms_error_m = optional_mm(j, "rms_error_mm").value_or(0.0);
    r.fit.max_error_m = optional_mm(j, "max_error_mm").value_or(0.0);
    r.arm_time_s = j.value("arm_time_s", 0.0);
    const json points = j.value("points", json::array());
    if (!points.is_array()) return invalid(path + ".points", "must be an array");
    for (std::size_t i = 0; i < points.size(); ++i) {
        auto point = parse_point(points[i], path + ".points[" + std::to_string(i) + "]");
        if (!point) return point.error();
        r.fit.points.push_back(*point);
        if (point->fitted) ++r.fit.fitted_count;
    }
    return r;
}

Result<GaugeCheck> parse_check(const json& j, const std::string& path) {
    if (!j.is_object()) return invalid(path, "must be an object");
    GaugeCheck c;
    auto at = time_field(j, kSection, path);
    if (!at) return at.error();
    c.at = *at;
    for (auto [key, target] : {std::pair{"height_mm", &c.height_m}, std::pair{"measured_mm", &c.measured_m},
                               std::pair{"distance_mm", &c.distance_m}}) {
        auto value = number_field(j, key, kSection, path);
        if (!value) return value.error();
        *target = *value / 1000;
    }
    c.sweep_version = j.value("sweep_version", 0);
    c.raised = j.value("raised", false);
    return c;
}

}  // namespace

Result<SensorCalibrationSection> parse_sensor_calibration(const json& document) {
    SensorCalibrationSection section;
    if (!document.contains(kSection)) return section;
    const json& s = document.at(kSection);
    if (!s.is_object()) return invalid("", "must be an object");
    if (s.contains("gain")) {
        auto gain = number_field(s, "gain", kSection, "");
        if (!gain) return invalid("gain", "must be a number");
        auto offset = number_field(s, "offset_v", kSection, "");
        if (!offset) return invalid("offset_v", "must be a number");
        section.gain = *gain;
        section.offset_v = *offset;
    }
    const json history = s.value("history", json::array());
    if (!history.is_array()) return invalid("history", "must be an array");
    for (std::size_t i = 0; i < history.size(); ++i) {
        auto record = parse_record(history[i], section.latest_version(), "history[" + std::to_string(i) + "]");
        if (!record) return record.error();
        section.history.push_back(*record);
    }
    const json checks = s.value("checks", json::array());
    if (!checks.is_array()) return invalid("checks", "must be an array");
    for (std::size_t i = 0; i < checks.size(); ++i) {
        auto check = parse_check(checks[i], "checks[" + std::to_string(i) + "]");
        if (!check) return check.error();
        section.checks.push_back(*check);
    }
    return section;
}

Result<sensor::SensorModel> calibrated_sensor(sensor::SensorModel nominal, const SensorCalibrationSection& section) {
    if (!section.gain) return nominal;
    auto curve = sensor::fitted_curve(nominal.curve, *section.gain, section.offset_v);
    if (!curve) return invalid("gain", curve.error().message);
    nominal.curve = std::move(curve).value();
    return nominal;
}

ordered_json sweep_record_json(const SweepRecord& r) {
    ordered_json points = ordered_json::array();
    for (const auto& p : r.fit.points) {
        points.push_back({{"distance_mm", rounded(p.point.distance_m * 1000, 2)},
                          {"volts", rounded(p.point.volts, 4)},
                          {"fitted", p.fitted},
                          {"residual_v", rounded(p.residual_v, 4)},
                          {"error_mm", nullable_mm(p.error_m)}});
    }
    return {{"version", r.version},
            {"at", iso_text(r.at)},
            {"gain", rounded(r.fit.gain, 5)},
            {"offset_v", rounded(r.fit.offset_v, 5)},
            {"fold_mm", nullable_mm(r.fit.fold_m)},
            {"rms_error_mm", rounded(r.fit.rms_error_m * 1000, 2)},
            {"max_error_mm", rounded(r.fit.max_error_m * 1000, 2)},
            {"arm_time_s", rounded(r.arm_time_s, 2)},
            {"points", points}};
}

ordered_json gauge_check_json(const GaugeCheck& c) {
    return {{"at", iso_text(c.at)},
            {"sweep_version", c.sweep_version},
            {"height_mm", rounded(c.height_m * 1000, 2)},
            {"measured_mm", rounded(c.measured_m * 1000, 2)},
            {"error_mm", rounded(c.error_m() * 1000, 2)},
            {"distance_mm", rounded(c.distance_m * 1000, 2)},
            {"raised", c.raised}};
}

ordered_json sensor_calibration_json(const SensorCalibrationSection& section) {
    ordered_json out = ordered_json::object();
    if (section.gain) {
        out["gain"] = rounded(*section.gain, 5);
        out["offset_v"] = rounded(section.offset_v, 5);
    }
    ordered_json history = ordered_json::array();
    for (const auto& r : section.history) history.push_back(sweep_record_json(r));
    out["history"] = history;
    ordered_json checks = ordered_json::array();
    for (const auto& c : section.checks) checks.push_back(gauge_check_json(c));
    out["checks"] = checks;
    return out;
}

Status save_sensor_calibration(const std::filesystem::path& file, const SensorCalibrationSection& section) {
    return save_section(file, kSection, sensor_calibration_json(section));
}

}  // namespace armd::calibration
