#include "sensor/sensor_config.hpp"

#include <nlohmann/json.hpp>

namespace armd::sensor {
namespace {

Error field_error(const std::string& field, const std::string& why) {
    return make_error("invalid_config", "sensor." + field + ": " + why);
}

Result<std::vector<CurvePoint>> parse_curve(const nlohmann::json& curve) {
    if (!curve.is_array()) return field_error("curve", "must be an array of [distance_mm, volts]");
    std::vector<CurvePoint> points;
    for (std::size_t i = 0; i < curve.size(); ++i) {
        const auto& p = curve[i];
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            return field_error("curve[" + std::to_string(i) + "]", "must be [distance_mm, volts]");
        points.push_back({p[0].get<double>() / 1000.0, p[1].get<double>()});
    }
    return points;
}

}  // namespace

Result<SensorModel> parse_sensor_model(const nlohmann::json& section) {
    if (!section.is_object()) return field_error("", "must be an object");
    SensorModel model;
    try {
        model.adc.reference_v = section.value("adc_reference_v", model.adc.reference_v);
        model.adc.bits = section.value("adc_bits", model.adc.bits);
        model.update_period_s = section.value("update_period_ms", model.update_period_s * 1000.0) / 1000.0;
        const double ambiguous_m = section.value("ambiguous_below_mm", 100.0) / 1000.0;
        if (section.contains("curve")) {
            auto points = parse_curve(section.at("curve"));
            if (!points) return points.error();
            auto curve = IrCurve::make(std::move(points.value()), ambiguous_m);
            if (!curve) return curve.error();
            model.curve = std::move(curve.value());
        } else {
            auto curve = IrCurve::make(IrCurve::gp2y0a21().points(), ambiguous_m);
            if (!curve) return curve.error();
            model.curve = std::move(curve.value());
        }
    } catch (const nlohmann::json::exception& e) {
        return field_error("", e.what());
    }
    if (model.adc.reference_v <= 0) return field_error("adc_reference_v", "must be > 0");
    if (model.adc.bits < 8 || model.adc.bits > 16) return field_error("adc_bits", "must be 8..16");
    if (model.update_period_s <= 0) return field_error("update_period_ms", "must be > 0");
    return model;
}

Result<SensorModel> sensor_model_from_config(const nlohmann::json& config) {
    if (!config.contains("sensor")) return SensorModel{};
    return parse_sensor_model(config.at("sensor"));
}

}  // namespace armd::sensor
