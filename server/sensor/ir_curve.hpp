#pragma once
// The Sharp GP2Y0A21YK0F's output voltage against distance. The output rises from 0 to a peak
// near 6-7 cm and then falls monotonically over the rated 10-80 cm range, so one voltage can mean
// two distances below the peak: readings there are flagged, never trusted (ERRATA: the paper's
// "greater voltage, greater distance" is wrong).
#include <string_view>
#include <vector>

#include "common/result.hpp"

namespace armd::sensor {

struct CurvePoint {
    double distance_m;
    double volts;
};

enum class Range {
    in_range,        // on the far branch, at or beyond the ambiguity limit
    near_ambiguous,  // closer than the ambiguity limit: the near branch gives the same voltage
    beyond_far,      // weaker than the curve's far end: farther than the table reaches
    above_peak       // stronger than the curve's peak: no distance gives it
};
std::string_view to_string(Range range);

struct DistanceReading {
    double distance_m;  // on the far branch; the far end for beyond_far, the peak for above_peak
    Range range;
};

class IrCurve {
public:
    // Points sorted by distance, rising to one peak and strictly falling after it.
    static Result<IrCurve> make(std::vector<CurvePoint> points, double ambiguous_below_m);
    // Datasheet-like typical curve (white paper, 90 % reflectance).
    static IrCurve gp2y0a21();

    // Linear between points; 0 V at 0 m and the far end's voltage beyond it.
    double volts_at(double distance_m) const;
    DistanceReading distance_at(double volts) const;

    double peak_distance_m() const { return points_[peak_].distance_m; }
    double ambiguous_below_m() const { return ambiguous_below_m_; }
    const std::vector<CurvePoint>& points() const { return points_; }

private:
    IrCurve(std::vector<CurvePoint> points, std::size_t peak, double ambiguous_below_m)
        : points_(std::move(points)), peak_(peak), ambiguous_below_m_(ambiguous_below_m) {}

    std::vector<CurvePoint> points_;
    std::size_t peak_;
    double ambiguous_below_m_;
};

}  // namespace armd::sensor
