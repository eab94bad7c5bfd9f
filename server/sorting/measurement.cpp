#include "sorting/measurement.hpp"

#include <algorithm>
#include <cmath>

namespace armd::sorting {
namespace {

constexpr double kMadToSigma = 1.4826;  // MAD of a normal distribution is 0.6745 sigma

double median(std::vector<double> v) {
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    const double upper = v[mid];
    if (v.size() % 2 == 1) return upper;
    return (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid))) / 2;
}

double mad(const std::vector<double>& v, double centre) {
    std::vector<double> deviations;
    deviations.reserve(v.size());
    for (double x : v) deviations.push_back(std::abs(x - centre));
    return median(std::move(deviations));
}

}  // namespace

Reading summarize(std::span<const device::IrSample> samples, const sensor::SensorModel& sensor,
                  const MeasurementSettings& settings) {
    Reading r;
    if (samples.empty()) return r;
    r.first_ms = samples.front().board_time_ms;
    r.last_ms = samples.back().board_time_ms;
    std::vector<double> all;
    double step = 0.0;
    for (const auto& s : samples) {
        r.raw.push_back(s.raw);
        all.push_back(s.volts);
        step = std::max(step, s.step_volts);
    }
    // In volts, as the board converted them: an SSC-32U's counts are four of the firmware's. The
    // scale is never tighter than one count, so a sample one count off is no outlier.
    const double centre = median(all);
    const double scale = std::max(step, kMadToSigma * mad(all, centre));
    std::vector<double> volts, distances;
    for (const double v : all) {
        if (std::abs(v - centre) > settings.outlier_mad_k * scale) continue;
        volts.push_back(v);
        distances.push_back(sensor.curve.distance_at(v).distance_m);
    }
    r.kept = static_cast<int>(volts.size());
    r.volts = median(volts);
    r.distance = sensor.curve.distance_at(r.volts);
    r.spread_m = kMadToSigma * mad(distances, median(distances));
    const double kept_share = static_cast<double>(r.kept) / static_cast<double>(samples.size());
    r.confidence = kept_share * std::max(0.0, 1.0 - r.spread_m / (2 * settings.max_spread_m));
    return r;
}

bool trustworthy(const Reading& reading, const MeasurementSettings& settings) {
    return reading.kept > 0 && reading.spread_m <= settings.max_spread_m &&
           reading.confidence >= settings.min_confidence;
}

}  // namespace armd::sorting
