#include "sensor/adc.hpp"

#include <algorithm>
#include <cmath>

namespace armd::sensor {

std::uint16_t Adc::to_raw(double volts) const {
    const double steps = (1 << bits);
    const double code = std::floor(volts / reference_v * steps);
    return static_cast<std::uint16_t>(std::clamp(code, 0.0, static_cast<double>(full_scale())));
}

double Adc::to_volts(std::uint16_t raw) const {
    return (raw + 0.5) * reference_v / (1 << bits);
}

}  // namespace armd::sensor
