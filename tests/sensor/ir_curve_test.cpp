#include "sensor/ir_curve.hpp"

#include <gtest/gtest.h>

using armd::sensor::IrCurve;
using armd::sensor::Range;

TEST(IrCurve, PeaksNearSixToSevenCentimetres) {
    const auto curve = IrCurve::gp2y0a21();
    EXPECT_GE(curve.peak_distance_m(), 0.055);
    EXPECT_LE(curve.peak_distance_m(), 0.075);
    EXPECT_GT(curve.volts_at(0.065), 3.0);
}

TEST(IrCurve, FallsBelowThePeak) {
    const auto curve = IrCurve::gp2y0a21();
    EXPECT_LT(curve.volts_at(0.02), curve.volts_at(0.05));
    EXPECT_DOUBLE_EQ(curve.volts_at(0.0), 0.0);
}

TEST(IrCurve, FallsOverTheRatedRange) {
    const auto curve = IrCurve::gp2y0a21();
    double previous = curve.volts_at(0.10);
    for (double d = 0.11; d <= 0.80; d += 0.01) {
        EXPECT_LT(curve.volts_at(d), previous) << d;
        previous = curve.volts_at(d);
    }
    EXPECT_NEAR(curve.volts_at(0.10), 2.3, 0.05);
    EXPECT_NEAR(curve.volts_at(0.80), 0.4, 0.05);
}

TEST(IrCurve, InverseRoundTripsOnTheFarBranch) {
    const auto curve = IrCurve::gp2y0a21();
    for (double d = 0.10; d <= 0.80; d += 0.035) {
        const auto reading = curve.distance_at(curve.volts_at(d));
        EXPECT_NEAR(reading.distance_m, d, 1e-9);
        EXPECT_EQ(reading.range, Range::in_range);
    }
}

TEST(IrCurve, NearRangeIsFlaggedAmbiguous) {
    const auto curve = IrCurve::gp2y0a21();
    // 4 cm on the near branch reads like ~8.8 cm on the far branch.
    const auto reading = curve.distance_at(curve.volts_at(0.04));
    EXPECT_EQ(reading.range, Range::near_ambiguous);
    EXPECT_GT(reading.distance_m, 0.07);
    EXPECT_LT(reading.distance_m, 0.10);
}

TEST(IrCurve, OutOfTableVoltagesAreFlagged) {
    const auto curve = IrCurve::gp2y0a21();
    EXPECT_EQ(curve.distance_at(0.1).range, Range::beyond_far);
    EXPECT_EQ(curve.distance_at(4.0).range, Range::above_peak);
}

TEST(IrCurve, RefusesACurveWithoutAFallingFarBranch) {
    EXPECT_FALSE(IrCurve::make({{0.05, 1.0}, {0.1, 2.0}, {0.2, 3.0}}, 0.1).ok());
    EXPECT_FALSE(IrCurve::make({{0.05, 3.0}, {0.1, 2.0}, {0.2, 2.5}}, 0.1).ok());
    EXPECT_FALSE(IrCurve::make({{0.1, 3.0}, {0.05, 2.0}, {0.2, 1.0}}, 0.1).ok());
}
