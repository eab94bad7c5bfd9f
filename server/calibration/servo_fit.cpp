#include "calibration/servo_fit.hpp"

#include <cmath>

#include "common/units.hpp"

namespace armd::calibration {
namespace {

constexpr double kMinSpanRad = 20.0 * kDeg;
constexpr double kMaxScaleChange = 0.30;

}  // namespace

Result<arm::ServoCalibration> fit_servo(const arm::ServoCalibration& current, const ReferencePoint& first,
                                        const ReferencePoint& second) {
    const double span = second.angle_rad - first.angle_rad;
    if (std::abs(span) < kMinSpanRad) {
        return make_error("references_too_close", "the two reference angles are " +
                                                      std::to_string(std::abs(span) / kDeg).substr(0, 4) +
                                                      "° apart; they need at least 20°");
    }
    const double slope = (second.pulse_us - first.pulse_us) / span;  // µs per radian, signed
    const double scale = std::abs(slope) / current.us_per_rad;
    if (std::abs(scale - 1.0) > kMaxScaleChange) {
        return make_error("implausible_fit", "the references give " + std::to_string(std::abs(slope) * kDeg).substr(0, 5) +
                                                 " µs per degree, " + std::to_string(std::lround(std::abs(scale - 1) * 100)) +
                                                 " % off the current " +
                                                 std::to_string(current.us_per_rad * kDeg).substr(0, 5) +
                                                 ": was each recorded at its own pose, on this joint?");
    }
    arm::ServoCalibration fitted = current;
    fitted.us_per_rad = std::abs(slope);
    fitted.direction = slope > 0 ? 1 : -1;
    fitted.neutral_us = first.pulse_us + slope * (current.neutral_rad - first.angle_rad);
    return fitted;
}

}  // namespace armd::calibration
