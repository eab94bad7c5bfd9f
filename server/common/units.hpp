#pragma once
// The unit conversions at the boundaries (docs/architecture.md, "SI units inside"): multiply a
// value in the named unit by the constant to get SI, divide an SI value by it to get the unit.
#include <numbers>

namespace armd {

inline constexpr double kDeg = std::numbers::pi / 180.0;  // one degree in radians
inline constexpr double kMm = 1e-3;                       // one millimetre in metres

}  // namespace armd
