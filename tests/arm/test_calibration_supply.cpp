#include <gtest/gtest.h>

#include <numbers>

#include "arm/servo_calibration.hpp"
#include "arm/supply.hpp"
#include "common/units.hpp"
#include "test_support.hpp"

namespace armd::arm {
namespace {

using testing::shipped_config;

TEST(ServoCalibration, AngleAndPulseRoundTripAcrossEveryJointsRange) {
    for (const JointConfig& j : shipped_config().joints) {
        for (int step = 0; step <= 100; ++step) {
            const double angle =
                j.limits.min_rad + step * (j.limits.max_rad - j.limits.min_rad) / 100.0;
            const auto pulse = pulse_for_angle(j.calibration, angle);
            ASSERT_TRUE(pulse.ok()) << j.name << " at " << angle / kDeg << " deg";
            const auto back = angle_for_pulse(j.calibration, pulse.value());
            ASSERT_TRUE(back.ok());
            EXPECT_NEAR(back.value(), angle, 1e-12) << j.name;
        }
    }
}

TEST(ServoCalibration, NeutralDirectionAndScaleFollowTheConfig) {
    const ArmConfig& arm = shipped_config();
    const ServoCalibration& shoulder = arm.joint(JointId::shoulder).calibration;
    EXPECT_NEAR(pulse_for_angle(shoulder, 90 * kDeg).value(), 1500.0, 1e-9);
    // Reversed servo: lowering the upper arm to horizontal lengthens the pulse.
    EXPECT_NEAR(pulse_for_angle(shoulder, 0.0).value(), 2400.0, 1e-9);
    const ServoCalibration& elbow = arm.joint(JointId::elbow).calibration;
    EXPECT_NEAR(pulse_for_angle(elbow, -90 * kDeg).value(), 1500.0, 1e-9);
    EXPECT_NEAR(pulse_for_angle(elbow, 0.0).value(), 2400.0, 1e-9);
}

TEST(ServoCalibration, PulsesOutsideTheServoRangeAreErrors) {
    const ServoCalibration& base = shipped_config().joint(JointId::base).calibration;
    EXPECT_EQ(pulse_for_angle(base, 100 * kDeg).error().code, "pulse_out_of_range");
    EXPECT_EQ(angle_for_pulse(base, 2401.0).error().code, "pulse_out_of_range");
    EXPECT_EQ(angle_for_pulse(base, 599.0).error().code, "pulse_out_of_range");
    EXPECT_TRUE(angle_for_pulse(base, 600.0).ok());
}

TEST(GripperCalibration, WidthAndPulseAreLinearBetweenTaughtPulses) {
    const GripperCalibration& g = shipped_config().gripper.calibration;
    EXPECT_NEAR(pulse_for_width(g, 0.032).value(), 1200.0, 1e-9);
    EXPECT_NEAR(pulse_for_width(g, 0.0).value(), 2200.0, 1e-9);
    EXPECT_NEAR(pulse_for_width(g, 0.016).value(), 1700.0, 1e-9);
    for (double w = 0.0; w <= 0.032; w += 0.001) {
        EXPECT_NEAR(width_for_pulse(g, pulse_for_width(g, w).value()).value(), w, 1e-12);
    }
    EXPECT_EQ(pulse_for_width(g, 0.040).error().code, "width_out_of_range");
    EXPECT_EQ(width_for_pulse(g, 2500.0).error().code, "pulse_out_of_range");
    // Beyond the taught open pulse the jaws sit at their stop.
    EXPECT_NEAR(width_for_pulse(g, 1000.0).value(), 0.032, 1e-12);
}

TEST(ServoSpec, SpeedFromSecondsPerSixtyDegrees) {
    const ServoSpec& base = shipped_config().joint(JointId::base).servo;
    EXPECT_NEAR(servo_speed_rad_per_s(base), (std::numbers::pi / 3.0) / 0.18, 1e-12);
    EXPECT_NEAR(servo_speed_rad_per_s(shipped_config().gripper.servo) * 0.16, 60 * kDeg, 1e-12);
}

TEST(Supply, AllSixServosExceedTheAdapterAsThePaperSays) {
    const Supply supply = supply_model(shipped_config());
    EXPECT_NEAR(moving_current_a(supply, ChannelSet().set()), 2.265, 1e-12);
    EXPECT_FALSE(within_budget(supply, ChannelSet().set()));
    ChannelSet without_gripper = ChannelSet().set();
    without_gripper.reset(4);
    EXPECT_NEAR(moving_current_a(supply, without_gripper), 2.085, 1e-12);
    EXPECT_TRUE(within_budget(supply, without_gripper));
    const double by_channel[] = {0.180, 0.830, 0.285, 0.450, 0.180, 0.340};
    for (int ch = 0; ch < kChannelCount; ++ch) {
        EXPECT_NEAR(moving_current_a(supply, ChannelSet().set(static_cast<std::size_t>(ch))),
                    by_channel[ch], 1e-12)
            << "channel " << ch;
    }
    EXPECT_EQ(moving_current_a(supply, ChannelSet()), 0.0);
}

}  // namespace
}  // namespace armd::arm
