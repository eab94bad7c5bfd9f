#include "sensor/adc.hpp"

#include <gtest/gtest.h>

using armd::sensor::Adc;

TEST(Adc, QuantisesToTenBitsAtFiveVolts) {
    const Adc adc;
    EXPECT_EQ(adc.to_raw(0.0), 0);
    EXPECT_EQ(adc.to_raw(2.5), 512);
    EXPECT_EQ(adc.to_raw(5.0), 1023);
    EXPECT_EQ(adc.to_raw(7.0), 1023);
    EXPECT_EQ(adc.to_raw(-1.0), 0);
}

TEST(Adc, VoltsAreTheCentreOfTheBin) {
    const Adc adc;
    for (std::uint16_t raw : {0, 1, 356, 1023}) {
        EXPECT_EQ(adc.to_raw(adc.to_volts(raw)), raw);
    }
    EXPECT_NEAR(adc.to_volts(356) - adc.to_volts(355), 5.0 / 1024, 1e-12);
}
