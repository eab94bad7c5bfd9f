#include "sensor/ir_curve.hpp"

#include <algorithm>
#include <string>

namespace armd::sensor {

std::string_view to_string(Range range) {
    switch (range) {
    case Range::in_range: return "in_range";
    case Range::near_ambiguous: return "near_ambiguous";
    case Range::beyond_far: return "beyond_far";
    case Range::above_peak: return "above_peak";
    }
    return "in_range";
}
namespace {

double lerp(const CurvePoint& a, const CurvePoint& b, double distance_m) {
    const double f = (distance_m - a.distance_m) / (b.distance_m - a.distance_m);
    return a.volts + f * (b.volts - a.volts);
}

Error curve_error(const std::string& message) { return make_error("invalid_sensor_curve", message); }

}  // namespace

Result<IrCurve> IrCurve::make(std::vector<CurvePoint> points, double ambiguous_below_m) {
    if (points.size() < 3) return curve_error("sensor.curve: needs at least 3 points");
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (points[i].distance_m <= 0 || points[i].volts < 0)
            return curve_error("sensor.curve[" + std::to_string(i) + "]: distance must be > 0, volts >= 0");
        if (i > 0 && points[i].distance_m <= points[i - 1].distance_m)
            return curve_error("sensor.curve[" + std::to_string(i) + "]: distances must increase");
    }
    const auto peak_it = std::max_element(points.begin(), points.end(),
                                          [](auto& a, auto& b) { return a.volts < b.volts; });
    const auto peak = static_cast<std::size_t>(peak_it - points.begin());
    for (std::size_t i = peak + 1; i < points.size(); ++i) {
        if (points[i].volts >= points[i - 1].volts)
            return curve_error("sensor.curve[" + std::to_string(i) + "]: voltage must fall beyond the peak");
    }
    if (peak + 1 == points.size()) return curve_error("sensor.curve: no falling far branch");
    if (ambiguous_below_m < points[peak].distance_m)
        return curve_error("sensor.ambiguous_below_mm: must not be closer than the curve's peak");
    return IrCurve(std::move(points), peak, ambiguous_below_m);
}

IrCurve IrCurve::gp2y0a21() {
    // Read off the datasheet's typical curve (Fig. "Analog output voltage vs. distance").
    static const std::vector<CurvePoint> typical = {
        {0.01, 0.50}, {0.02, 1.20}, {0.03, 1.90}, {0.04, 2.50}, {0.05, 2.90}, {0.06, 3.10},
        {0.07, 3.05}, {0.08, 2.80}, {0.09, 2.55}, {0.10, 2.30}, {0.12, 1.95}, {0.13, 1.82},
        {0.14, 1.72}, {0.15, 1.65}, {0.20, 1.30}, {0.25, 1.08}, {0.30, 0.92}, {0.35, 0.82},
        {0.40, 0.74}, {0.50, 0.60}, {0.60, 0.50}, {0.70, 0.45}, {0.80, 0.40}};
    return std::move(make(typical, 0.10).value());
}

double IrCurve::volts_at(double distance_m) const {
    if (distance_m <= 0) return 0.0;
    if (distance_m >= points_.back().distance_m) return points_.back().volts;
    if (distance_m <= points_.front().distance_m)
        return lerp({0.0, 0.0}, points_.front(), distance_m);
    const auto next = std::upper_bound(points_.begin(), points_.end(), distance_m,
                                       [](double d, const CurvePoint& p) { return d < p.distance_m; });
    return lerp(*(next - 1), *next, distance_m);
}

DistanceReading IrCurve::distance_at(double volts) const {
    const auto far_begin = points_.begin() + static_cast<std::ptrdiff_t>(peak_);
    if (volts > far_begin->volts) return {far_begin->distance_m, Range::above_peak};
    if (volts < points_.back().volts) return {points_.back().distance_m, Range::beyond_far};
    // The far branch falls: find the first point at or below the voltage.
    const auto below = std::find_if(far_begin, points_.end(), [&](auto& p) { return p.volts <= volts; });
    double distance_m = below->distance_m;
    if (below != far_begin && below->volts < volts) {
        const auto& above = *(below - 1);
        const double f = (above.volts - volts) / (above.volts - below->volts);
        distance_m = above.distance_m + f * (below->distance_m - above.distance_m);
    }
    const Range range = distance_m < ambiguous_below_m_ ? Range::near_ambiguous : Range::in_range;
    return {distance_m, range};
}

}  // namespace armd::sensor
