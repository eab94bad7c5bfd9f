#pragma once
// The BotBoarduino's 10-bit ADC with the 5 V supply as reference (A0 reads the sensor).
#include <cstdint>

namespace armd::sensor {

struct Adc {
    double reference_v = 5.0;
    int bits = 10;

    int full_scale() const { return (1 << bits) - 1; }
    // Truncating, as the AVR's successive approximation does; clamped to the converter's range.
    std::uint16_t to_raw(double volts) const;
    // The centre of the raw value's voltage bin.
    double to_volts(std::uint16_t raw) const;
};

}  // namespace armd::sensor
