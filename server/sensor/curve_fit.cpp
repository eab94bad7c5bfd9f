#include "sensor/curve_fit.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace armd::sensor {
namespace {

constexpr int kMinPoints = 6;
constexpr double kMinSpanM = 0.050;
constexpr double kMinGain = 0.6;
constexpr double kMaxGain = 1.4;
constexpr double kMaxOffsetV = 0.5;
constexpr double kMaxResidualV = 0.08;  // 16 ADC steps, ten times the sensor's typical ripple

std::string mm(double m) { return std::to_string(std::lround(m * 1000)) + " mm"; }
std::string fixed(double v, int digits) { return std::to_string(v).substr(0, static_cast<std::size_t>(digits)); }

// Where the voltage peaks as the sensor comes down; none when the nearest point is the peak.
std::optional<double> fold_of(const std::vector<SweepPoint>& by_distance) {
    const auto peak = std::max_element(by_distance.begin(), by_distance.end(),
                                       [](const auto& a, const auto& b) { return a.volts < b.volts; });
    if (peak == by_distance.begin()) return std::nullopt;
    return peak->distance_m;
}

struct Line {
    double gain;
    double offset_v;
};

// Least squares of v = gain x typical + offset over the far-branch points.
Line least_squares(const std::vector<FittedPoint>& points, const IrCurve& typical) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& p : points) {
        if (!p.fitted) continue;
        const double x = typical.volts_at(p.point.distance_m);
        n += 1;
        sx += x;
        sy += p.point.volts;
        sxx += x * x;
        sxy += x * p.point.volts;
    }
    const double gain = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    return {gain, (sy - gain * sx) / n};
}

Status check_plausible(const Line& line) {
    if (line.gain >= kMinGain && line.gain <= kMaxGain && std::abs(line.offset_v) <= kMaxOffsetV) return Ok{};
    return make_error("sensor_fit_implausible",
                      "the sweep gives a gain of " + fixed(line.gain, 5) + " and an offset of " + fixed(line.offset_v, 5) +
                          " V on the GP2Y0A21's typical curve (plausible: 0.6-1.4 and within 0.5 V): is the table "
                          "under the sensor empty, and is the sensor a GP2Y0A21?");
}

}  // namespace

Result<SensorFit> fit_sensor(std::vector<SweepPoint> points, const IrCurve& typical) {
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.distance_m < b.distance_m; });
    SensorFit fit;
    fit.fold_m = points.empty() ? std::nullopt : fold_of(points);
    const double far_from = std::max(fit.fold_m.value_or(0.0), typical.peak_distance_m());
    for (const auto& p : points) {
        fit.points.push_back({p, p.distance_m > far_from, 0.0, std::nullopt});
        if (fit.points.back().fitted) ++fit.fitted_count;
    }
    const auto first = std::find_if(fit.points.begin(), fit.points.end(), [](const auto& p) { return p.fitted; });
    const double span = first == fit.points.end() ? 0.0 : fit.points.back().point.distance_m - first->point.distance_m;
    if (fit.fitted_count < kMinPoints || span < kMinSpanM)
        return make_error("sweep_too_short", std::to_string(fit.fitted_count) + " points over " + mm(span) +
                                                 " on the far branch; a fit needs 6 over 50 mm");
    const Line line = least_squares(fit.points, typical);
    if (auto plausible = check_plausible(line); !plausible) return plausible.error();
    fit.gain = line.gain;
    fit.offset_v = line.offset_v;
    auto curve = fitted_curve(typical, line.gain, line.offset_v);
    if (!curve) return curve.error();
    double sum_sq = 0;
    int with_error = 0;
    for (auto& p : fit.points) {
        p.residual_v = p.point.volts - (line.gain * typical.volts_at(p.point.distance_m) + line.offset_v);
        const auto read = curve->distance_at(p.point.volts);
        if (read.range != Range::beyond_far && read.range != Range::above_peak)
            p.error_m = read.distance_m - p.point.distance_m;
        if (!p.fitted) continue;
        if (std::abs(p.residual_v) > kMaxResidualV)
            return make_error("sensor_fit_poor", "at " + mm(p.point.distance_m) + " the sensor read " + fixed(p.point.volts, 5) +
                                                     " V, " + fixed(std::abs(p.residual_v), 4) +
                                                     " V off the fitted curve: did something stand under the sensor "
                                                     "during the sweep?");
        if (!p.error_m) continue;
        sum_sq += *p.error_m * *p.error_m;
        fit.max_error_m = std::max(fit.max_error_m, std::abs(*p.error_m));
        ++with_error;
    }
    fit.rms_error_m = with_error > 0 ? std::sqrt(sum_sq / with_error) : 0.0;
    return fit;
}

Result<IrCurve> fitted_curve(const IrCurve& typical, double gain, double offset_v) {
    std::vector<CurvePoint> points = typical.points();
    for (auto& p : points) {
        p.volts = gain * p.volts + offset_v;
        if (p.volts <= 0)
            return make_error("sensor_fit_implausible", "the fitted curve falls to 0 V at " + mm(p.distance_m));
    }
    return IrCurve::make(std::move(points), typical.ambiguous_below_m());
}

}  // namespace armd::sensor
