#include "sorting/classifier.hpp"

#include <algorithm>
#include <cmath>

namespace armd::sorting {

bool occupied(const Reading& reading, const Thresholds& thresholds) {
    return reading.ambiguous() || reading.distance.distance_m < thresholds.baseline_m - thresholds.empty_margin_m;
}

store::HeightClass classify(double distance_m, const Thresholds& thresholds) {
    return distance_m < thresholds.tall_below_m ? store::HeightClass::tall_object : store::HeightClass::short_object;
}

std::optional<double> resolve_ambiguous(const Reading& low, const Reading& high, double raise_m,
                                        const sensor::SensorModel& sensor, double consistency_v) {
    // Every distance whose voltage, and whose voltage raise_m farther, match both readings: one
    // run of such distances is one answer, the best-fitting of them; two runs are two answers.
    constexpr double kStep = 0.00025;
    const double far_end = sensor.curve.points().back().distance_m - raise_m;
    std::optional<double> best;
    double best_error = consistency_v;
    int runs = 0;
    bool in_run = false;
    for (double d = kStep; d <= far_end; d += kStep) {
        const double error = std::max(std::abs(sensor.curve.volts_at(d) - low.volts),
                                      std::abs(sensor.curve.volts_at(d + raise_m) - high.volts));
        const bool fits = error <= consistency_v;
        if (fits && !in_run) ++runs;
        in_run = fits;
        if (fits && error <= best_error) {
            best_error = error;
            best = d;
        }
    }
    if (runs != 1) return std::nullopt;
    return best;
}

}  // namespace armd::sorting
