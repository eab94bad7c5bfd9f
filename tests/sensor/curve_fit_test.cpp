// This sensor's curve from a sweep: the fit finds the gain and offset a unit's curve has over the
// typical one, locates the fold, and refuses sweeps it cannot trust.
#include <gtest/gtest.h>

#include <random>

#include "sensor/curve_fit.hpp"

namespace armd::sensor {
namespace {

// A sweep as the arm takes it: 53 to 180 mm every 5 mm, each voltage the true unit's with noise
// of a few ADC steps (4.9 mV each).
std::vector<SweepPoint> sweep(double gain, double offset_v, unsigned seed = 7) {
    const IrCurve typical = IrCurve::gp2y0a21();
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, 0.005);
    std::vector<SweepPoint> points;
    for (double d = 0.053; d <= 0.180; d += 0.005) points.push_back({d, gain * typical.volts_at(d) + offset_v + noise(random)});
    return points;
}

TEST(CurveFit, FindsTheUnitsGainAndOffsetAndTheFold) {
    const auto fit = fit_sensor(sweep(0.93, 0.12), IrCurve::gp2y0a21());
    ASSERT_TRUE(fit) << fit.error().message;
    EXPECT_NEAR(fit->gain, 0.93, 0.01);
    EXPECT_NEAR(fit->offset_v, 0.12, 0.015);
    ASSERT_TRUE(fit->fold_m);
    EXPECT_NEAR(*fit->fold_m, 0.060, 0.0051);
    EXPECT_LT(fit->rms_error_m, 0.001);
    // The points nearer than the fold are on the near branch: kept, shown, not fitted.
    EXPECT_FALSE(fit->points.front().fitted);
    EXPECT_TRUE(fit->points.back().fitted);
    EXPECT_EQ(fit->fitted_count, static_cast<int>(std::count_if(fit->points.begin(), fit->points.end(),
                                                                [](const auto& p) { return p.fitted; })));
}

TEST(CurveFit, ASweepThatNeverReachesTheFoldSaysSo) {
    auto points = sweep(1.05, -0.08);
    std::erase_if(points, [](const SweepPoint& p) { return p.distance_m < 0.075; });
    const auto fit = fit_sensor(points, IrCurve::gp2y0a21());
    ASSERT_TRUE(fit) << fit.error().message;
    EXPECT_FALSE(fit->fold_m);
    EXPECT_NEAR(fit->gain, 1.05, 0.015);
}

TEST(CurveFit, TheFittedCurveReadsTheUnitsVoltagesAtTheirDistances) {
    const auto curve = fitted_curve(IrCurve::gp2y0a21(), 0.9, 0.15);
    ASSERT_TRUE(curve);
    const double volts = 0.9 * IrCurve::gp2y0a21().volts_at(0.138) + 0.15;
    EXPECT_NEAR(curve->distance_at(volts).distance_m, 0.138, 1e-6);
    EXPECT_EQ(curve->ambiguous_below_m(), IrCurve::gp2y0a21().ambiguous_below_m());
}

TEST(CurveFit, TooFewPointsAreRefused) {
    auto points = sweep(1.0, 0.0);
    points.resize(6);  // 53..78 mm: most on the near branch
    const auto fit = fit_sensor(points, IrCurve::gp2y0a21());
    ASSERT_FALSE(fit);
    EXPECT_EQ(fit.error().code, "sweep_too_short");
}

TEST(CurveFit, AnotherKindOfSensorIsImplausible) {
    const auto fit = fit_sensor(sweep(0.4, 0.0), IrCurve::gp2y0a21());
    ASSERT_FALSE(fit);
    EXPECT_EQ(fit.error().code, "sensor_fit_implausible");
}

TEST(CurveFit, AnObjectUnderTheSensorForPartOfTheSweepMakesTheFitPoor) {
    auto points = sweep(1.0, 0.0);
    // A 40 mm block under the sensor for the last stops: they read 40 mm nearer than they stand.
    for (auto& p : points) {
        if (p.distance_m > 0.150) p.volts = IrCurve::gp2y0a21().volts_at(p.distance_m - 0.040);
    }
    const auto fit = fit_sensor(points, IrCurve::gp2y0a21());
    ASSERT_FALSE(fit);
    EXPECT_EQ(fit.error().code, "sensor_fit_poor") << fit.error().message;
}

}  // namespace
}  // namespace armd::sensor
