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
    // A run ends only where the fit misses by more than twice the limit. At the curve's peak,
    // where the branches meet, a reading just under the peak fits the near branch and a sliver
    // of the far one a few mm on, parted by a hair's miss at the peak itself: one answer, which
    // an SSC-32U's coarse 8-bit counts land on often.
    constexpr double kStep = 0.00025;
    const double far_end = sensor.curve.points().back().distance_m - raise_m;
    const double run_ends_above = 2 * consistency_v;
    std::optional<double> best;
    double best_error = consistency_v;
    int runs = 0;
    bool in_run = false;
    for (double d = kStep; d <= far_end; d += kStep) {
        const double error = std::max(std::abs(sensor.curve.volts_at(d) - low.volts),
                                      std::abs(sensor.curve.volts_at(d + raise_m) - high.volts));
        const bool fits = error <= consistency_v;
        if (fits && !in_run) ++runs;
        in_run = fits || (in_run && error <= run_ends_above);
        if (fits && error <= best_error) {
            best_error = error;
            best = d;
        }
    }
    if (runs != 1) return std::nullopt;
    return best;
}

}  // namespace armd::sorting
