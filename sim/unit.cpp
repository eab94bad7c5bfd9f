#include "sim/unit.hpp"

#include <cmath>
#include <fstream>
#include <random>

#include "common/units.hpp"

namespace armd::sim {
namespace {

// Hitec's servos have a 24-tooth output spline, 15° a tooth: a horn pressed on at the tooth
// nearest the intended position is off by up to half of one.
constexpr double kMaxOffsetRad = 7.5 * kDeg;
// Assumed: Hitec publishes no spread of µs per degree; ±5 % turns a 90° move 4.5° off.
constexpr double kMaxScaleError = 0.05;
// GP2Y0A21YK0F datasheet: 0.25–0.55 V at 80 cm, and 1.65–2.15 V more at 10 cm than at 80 cm.
constexpr double kMinFarV = 0.25, kMaxFarV = 0.55;
constexpr double kMinSpanV = 1.65, kMaxSpanV = 2.15;
constexpr double kNearM = 0.10, kFarM = 0.80;

Error invalid(const std::string& field, const std::string& why) {
    return make_error("invalid_unit", "unit." + field + ": " + why);
}

Result<double> number(const nlohmann::json& object, const char* key, double fallback, const std::string& where) {
    if (!object.contains(key)) return fallback;
    if (!object.at(key).is_number()) return invalid(where + "." + key, "must be a number");
    return object.at(key).get<double>();
}

Result<ServoVariation> parse_servo(const nlohmann::json& j, const std::string& where) {
    if (!j.is_object()) return invalid(where, "must be an object");
    ServoVariation v;
    auto offset = number(j, "offset_deg", 0.0, where);
    if (!offset) return offset.error();
    if (std::abs(*offset) > 45) return invalid(where + ".offset_deg", "must be within ±45");
    v.offset_rad = *offset * kDeg;
    auto scale = number(j, "scale", 1.0, where);
    if (!scale) return scale.error();
    if (*scale < 0.5 || *scale > 1.5) return invalid(where + ".scale", "must be in [0.5, 1.5]");
    v.scale = *scale;
    if (j.contains("reversed")) {
        if (!j.at("reversed").is_boolean()) return invalid(where + ".reversed", "must be true or false");
        v.reversed = j.at("reversed").get<bool>();
    }
    if (j.contains("stops_deg")) {
        const auto& stops = j.at("stops_deg");
        const std::string field = where + ".stops_deg";
        if (!stops.is_array() || stops.size() != 2 || !stops[0].is_number() || !stops[1].is_number())
            return invalid(field, "must be [min, max] in degrees");
        const double lo = stops[0].get<double>(), hi = stops[1].get<double>();
        if (!(lo < hi)) return invalid(field, "min must be below max");
        if (std::abs(lo) > 270 || std::abs(hi) > 270) return invalid(field, "must be within ±270");
        v.stops_rad = std::array<double, 2>{lo * kDeg, hi * kDeg};
    }
    return v;
}

Result<SensorVariation> parse_sensor(const nlohmann::json& j) {
    if (!j.is_object()) return invalid("sensor", "must be an object");
    SensorVariation v;
    auto gain = number(j, "gain", 1.0, "sensor");
    if (!gain) return gain.error();
    if (*gain < 0.5 || *gain > 1.5) return invalid("sensor.gain", "must be in [0.5, 1.5]");
    auto offset = number(j, "offset_v", 0.0, "sensor");
    if (!offset) return offset.error();
    if (std::abs(*offset) > 0.5) return invalid("sensor.offset_v", "must be within ±0.5");
    v.gain = *gain;
    v.offset_v = *offset;
    return v;
}

}  // namespace

Unit unit_from_seed(unsigned seed, const sensor::IrCurve& nominal) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> offset(-kMaxOffsetRad, kMaxOffsetRad);
    std::uniform_real_distribution<double> scale(1 - kMaxScaleError, 1 + kMaxScaleError);
    Unit unit;
    for (auto& joint : unit.joints) {
        joint.offset_rad = offset(random);
        joint.scale = scale(random);
    }
    const double far_v = std::uniform_real_distribution<double>(kMinFarV, kMaxFarV)(random);
    const double span_v = std::uniform_real_distribution<double>(kMinSpanV, kMaxSpanV)(random);
    const double nominal_far = nominal.volts_at(kFarM);
    unit.sensor.gain = span_v / (nominal.volts_at(kNearM) - nominal_far);
    unit.sensor.offset_v = far_v - unit.sensor.gain * nominal_far;
    return unit;
}

Result<Unit> parse_unit(const nlohmann::json& doc) {
    if (!doc.is_object()) return invalid("", "must be a JSON object");
    Unit unit;
    if (doc.contains("joints")) {
        const auto& joints = doc.at("joints");
        if (!joints.is_array() || joints.size() != unit.joints.size())
            return invalid("joints", "must list the 5 joints, base to wrist rotate");
        for (std::size_t i = 0; i < unit.joints.size(); ++i) {
            auto joint = parse_servo(joints[i], "joints[" + std::to_string(i) + "]");
            if (!joint) return joint.error();
            unit.joints[i] = *joint;
        }
    }
    if (doc.contains("sensor")) {
        auto sensor = parse_sensor(doc.at("sensor"));
        if (!sensor) return sensor.error();
        unit.sensor = *sensor;
    }
    return unit;
}

Result<Unit> load_unit(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) return make_error("unit_unreadable", "cannot read the unit file " + file.string());
    const auto doc = nlohmann::json::parse(in, nullptr, false);
    if (doc.is_discarded()) return make_error("unit_unreadable", file.string() + " is not JSON");
    return parse_unit(doc);
}

nlohmann::json unit_json(const Unit& unit) {
    nlohmann::json joints = nlohmann::json::array();
    for (const auto& j : unit.joints) {
        nlohmann::json joint = {{"offset_deg", j.offset_rad / kDeg}, {"scale", j.scale}, {"reversed", j.reversed}};
        if (j.stops_rad) joint["stops_deg"] = {(*j.stops_rad)[0] / kDeg, (*j.stops_rad)[1] / kDeg};
        joints.push_back(joint);
    }
    return {{"joints", joints}, {"sensor", {{"gain", unit.sensor.gain}, {"offset_v", unit.sensor.offset_v}}}};
}

Result<std::optional<Unit>> choose_unit(const std::optional<std::filesystem::path>& file,
                                        const std::optional<unsigned>& seed, const sensor::SensorModel& nominal) {
    if (!file && !seed) return std::optional<Unit>{};
    Result<Unit> unit = file ? load_unit(*file) : Result<Unit>(unit_from_seed(*seed, nominal.curve));
    if (!unit) return unit.error();
    if (auto sensor = true_sensor(nominal, *unit); !sensor) return sensor.error();
    return std::optional<Unit>(*unit);
}

arm::ArmConfig true_arm(arm::ArmConfig nominal, const Unit& unit) {
    for (std::size_t i = 0; i < unit.joints.size(); ++i) {
        auto& cal = nominal.joints[i].calibration;
        const auto& v = unit.joints[i];
        cal.neutral_rad += v.offset_rad;
        cal.us_per_rad *= v.scale;
        if (v.reversed) cal.direction = -cal.direction;
    }
    return nominal;
}

Result<sensor::SensorModel> true_sensor(sensor::SensorModel nominal, const Unit& unit) {
    std::vector<sensor::CurvePoint> points = nominal.curve.points();
    for (auto& p : points) {
        p.volts = unit.sensor.gain * p.volts + unit.sensor.offset_v;
        if (p.volts <= 0)
            return invalid("sensor", "the curve would fall to 0 V at " + std::to_string(p.distance_m * 1000).substr(0, 5) + " mm");
    }
    // A positive gain keeps the curve's shape, which is all make() checks.
    auto curve = sensor::IrCurve::make(std::move(points), nominal.curve.ambiguous_below_m());
    if (!curve) return invalid("sensor", curve.error().message);
    nominal.curve = std::move(curve).value();
    return nominal;
}

}  // namespace armd::sim
