// Two reference points fix a servo's line: offset, scale and direction come back exactly.
#include <gtest/gtest.h>

#include "calibration/servo_fit.hpp"
#include "common/units.hpp"

namespace armd::calibration {
namespace {

arm::ServoCalibration nominal() {
    arm::ServoCalibration c;
    c.neutral_us = 1500;
    c.neutral_rad = 90 * kDeg;
    c.us_per_rad = 10.0 / kDeg;
    c.direction = -1;
    return c;
}

// Where a servo with this true calibration puts `angle`.
ReferencePoint seen(const arm::ServoCalibration& truth, double angle_deg) {
    return {angle_deg * kDeg, arm::pulse_for_angle(truth, angle_deg * kDeg).value()};
}

TEST(ServoFit, TwoReferencesRecoverTheOffsetTheScaleAndTheDirection) {
    for (const int direction : {1, -1}) {
        arm::ServoCalibration truth = nominal();
        truth.neutral_rad += 6.5 * kDeg;
        truth.us_per_rad *= 1.04;
        truth.direction = direction;
        const auto fitted = fit_servo(nominal(), seen(truth, 90), seen(truth, 135));
        ASSERT_TRUE(fitted.ok()) << fitted.error().message;
        EXPECT_EQ(fitted->direction, direction);
        EXPECT_NEAR(fitted->us_per_rad, truth.us_per_rad, 1e-9);
        EXPECT_DOUBLE_EQ(fitted->neutral_rad, nominal().neutral_rad) << "the neutral angle is the config's";
        for (const double angle : {20.0, 45.0, 100.0, 160.0}) {
            EXPECT_NEAR(arm::pulse_for_angle(*fitted, angle * kDeg).value(),
                        arm::pulse_for_angle(truth, angle * kDeg).value(), 1e-9);
        }
        EXPECT_EQ(fitted->min_us, nominal().min_us);
        EXPECT_EQ(fitted->max_us, nominal().max_us);
    }
}

TEST(ServoFit, ReferencesTooCloseOrOutOfAllProportionAreRefused) {
    const auto close = fit_servo(nominal(), {90 * kDeg, 1500}, {100 * kDeg, 1400});
    ASSERT_FALSE(close.ok());
    EXPECT_EQ(close.error().code, "references_too_close");
    // 45° apart but the same pulse: nothing was jogged between the two.
    const auto still = fit_servo(nominal(), {90 * kDeg, 1500}, {135 * kDeg, 1500});
    ASSERT_FALSE(still.ok());
    EXPECT_EQ(still.error().code, "implausible_fit");
    const auto far = fit_servo(nominal(), {90 * kDeg, 1500}, {135 * kDeg, 800});  // 15.6 µs/°
    ASSERT_FALSE(far.ok());
    EXPECT_EQ(far.error().code, "implausible_fit");
    EXPECT_NE(far.error().message.find("15.55"), std::string::npos) << far.error().message;
}

}  // namespace
}  // namespace armd::calibration
