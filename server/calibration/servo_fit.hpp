#pragma once
// A servo's calibration from two reference poses: at each, the operator has jogged the joint
// until the real arm matches a drawn pose whose angle is known, and the pulse then commanded is
// recorded. Two points fix the line pulse(angle): its slope is the scale, its sign the
// direction, and where it crosses the config's neutral angle is the neutral pulse.
#include "arm/servo_calibration.hpp"
#include "common/result.hpp"

namespace armd::calibration {

struct ReferencePoint {
    double angle_rad = 0.0;  // the reference pose's angle
    double pulse_us = 0.0;   // the pulse that put the real joint there
};

// The pulse range (min_us, max_us) and the neutral angle stay as `current` has them. Error codes:
// "references_too_close" (angles under 20° apart: a degree of error in either becomes 5 % of
// scale), "implausible_fit" (a scale more than 30 % off the current one: a reference recorded at
// the wrong pose, or the wrong joint jogged).
Result<arm::ServoCalibration> fit_servo(const arm::ServoCalibration& current, const ReferencePoint& first,
                                        const ReferencePoint& second);

}  // namespace armd::calibration
