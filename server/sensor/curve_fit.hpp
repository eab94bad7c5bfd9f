#pragma once
// This sensor's curve from a sweep: the calibrated arm has held it at known distances over the
// empty table and read the voltage at each. GP2Y0A21 units differ from the datasheet's typical
// curve mostly in output level and span (its spread: 0.25-0.55 V at 80 cm, 1.65-2.15 V from 80 to
// 10 cm), so the model is the typical curve scaled and shifted in volts, v = gain x typical(d) +
// offset_v, fitted by least squares to the far-branch points. The near-range fold is where the
// sweep's voltage stops rising as the sensor comes down; points closer than it are not fitted.
#include <optional>
#include <vector>

#include "common/result.hpp"
#include "sensor/ir_curve.hpp"

namespace armd::sensor {

struct SweepPoint {
    double distance_m = 0.0;  // sensor to table along its ray, from the calibrated arm's pose
    double volts = 0.0;       // median of the samples taken there
};

struct FittedPoint {
    SweepPoint point;
    bool fitted = false;             // on the far branch: part of the fit
    double residual_v = 0.0;         // measured less fitted voltage
    std::optional<double> error_m;   // what the fitted curve makes of the voltage, less the truth
};

struct SensorFit {
    double gain = 1.0;
    double offset_v = 0.0;
    std::vector<FittedPoint> points;  // by distance
    std::optional<double> fold_m;     // none: the voltage still rose at the sweep's lowest point
    double rms_error_m = 0.0;         // over the fitted points the fitted curve can read
    double max_error_m = 0.0;
    int fitted_count = 0;
};

// Error codes: "sweep_too_short" (fewer than 6 far-branch points, or under 50 mm between the
// nearest and farthest), "sensor_fit_implausible" (a gain outside 0.6-1.4 or an offset beyond
// 0.5 V: not a GP2Y0A21, or not the empty table it saw), "sensor_fit_poor" (a far-branch point
// more than 0.08 V off the fitted curve: something stood under the sensor, or it is another kind).
Result<SensorFit> fit_sensor(std::vector<SweepPoint> points, const IrCurve& typical);

// The typical curve as this sensor has it: every point's voltage scaled and shifted. The fold
// stays where the typical curve has it, since the model moves voltages only.
Result<IrCurve> fitted_curve(const IrCurve& typical, double gain, double offset_v);

}  // namespace armd::sensor
