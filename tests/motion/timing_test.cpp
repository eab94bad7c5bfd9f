// Joint-space moves timed from each servo's speed cap, through the calibrations.
#include <gtest/gtest.h>

#include "motion/joint_move.hpp"
#include "motion_support.hpp"

namespace armd::motion {
namespace {

using testing::deg;
using testing::neutral_state;
using testing::shipped_arm;
using testing::shipped_model;
using testing::wire_line;

TEST(SpeedCap, IsTheMarginOfTheRatedNoLoadSpeedInMicrosecondsPerSecond) {
    const MotionModel model = shipped_model();
    // 10 us/deg and 60 deg per datasheet interval: 0.8 * 600 us / 0.14 s for the HS-805BB.
    EXPECT_EQ(model.channels[1].speed_us_per_s, 3428);
    EXPECT_EQ(model.channels[0].speed_us_per_s, 2666);   // HS-485HB, 0.18 s
    EXPECT_EQ(model.channels[2].speed_us_per_s, 2086);   // HS-755HB, 0.23 s
    EXPECT_EQ(model.channels[4].speed_us_per_s, 3000);   // HS-422 gripper, 0.16 s
    EXPECT_EQ(model.channels[1].current_ma, 830);
    EXPECT_EQ(model.budget_ma, 2250);
}

TEST(SpeedCap, FollowsTheConfiguredMarginAndBudget) {
    MotionSettings settings;
    settings.speed_margin = 0.5;
    settings.budget_a = 1.5;
    const MotionModel model = shipped_model(settings);
    EXPECT_EQ(model.channels[1].speed_us_per_s, 2142);
    EXPECT_EQ(model.budget_ma, 1500);
}

TEST(SpeedCap, RefusesAMarginOutsideZeroToOne) {
    MotionSettings settings;
    settings.speed_margin = 1.2;
    const auto model = make_motion_model(shipped_arm(), settings);
    ASSERT_FALSE(model.ok());
    EXPECT_EQ(model.error().code, "invalid_settings");
}

TEST(JointMove, LastsTheServosRampInWholeFrames) {
    const MotionModel model = shipped_model();
    ArmState to = neutral_state();
    to.q[0] = deg(30.0);   // 300 us at 2666 us/s: 113 ms, six 20 ms frames
    const auto plan = plan_joint_move(model, neutral_state(), to);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    ASSERT_EQ(plan->steps.size(), 1u);
    EXPECT_EQ(wire_line(plan->steps[0]), "#0P1800S2666");
    EXPECT_DOUBLE_EQ(plan->steps[0].start_s, 0.0);
    EXPECT_DOUBLE_EQ(plan->steps[0].finish_s, 0.120);
}

TEST(JointMove, TimesTheGripperFromItsWidthThroughItsCalibration) {
    const MotionModel model = shipped_model();
    ArmState to = neutral_state();
    to.gripper_width_m = 0.016;   // halfway between open (1200 us) and closed (2200 us)
    const auto plan = plan_joint_move(model, neutral_state(), to);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    ASSERT_EQ(plan->steps.size(), 1u);
    EXPECT_EQ(wire_line(plan->steps[0]), "#4P1700S3000");
    EXPECT_DOUBLE_EQ(plan->duration_s(), 0.180);   // 500 us at 3000 us/s: 167 ms, nine frames
}

TEST(JointMove, WithNothingToMoveIsEmpty) {
    const auto plan = plan_joint_move(shipped_model(), neutral_state(), neutral_state());
    ASSERT_TRUE(plan.ok());
    EXPECT_TRUE(plan->steps.empty());
    EXPECT_DOUBLE_EQ(plan->duration_s(), 0.0);
}

TEST(JointMove, RefusesAPulseOutsideTheCalibratedRangeInsteadOfClamping) {
    ArmState to = neutral_state();
    to.q[3] = deg(95.0);   // 2450 us against a 2400 us maximum
    const auto plan = plan_joint_move(shipped_model(), neutral_state(), to);
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().code, "pulse_out_of_range");
    EXPECT_NE(plan.error().message.find("wrist"), std::string::npos);
}

TEST(JointMove, RefusesAGripperWidthBeyondItsOpening) {
    ArmState to = neutral_state();
    to.gripper_width_m = 0.040;
    const auto plan = plan_joint_move(shipped_model(), neutral_state(), to);
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().code, "width_out_of_range");
}

TEST(JointMove, RefusesAStartStateOutsideTheCalibratedRange) {
    ArmState from = neutral_state();
    from.q[0] = deg(-100.0);
    const auto plan = plan_joint_move(shipped_model(), from, neutral_state());
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().code, "pulse_out_of_range");
}

}  // namespace
}  // namespace armd::motion
