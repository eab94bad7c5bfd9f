// Straight vertical approach and retreat through the IK: on the line, synchronised, within the
// servos' speeds and the budget, and refused whole when any waypoint cannot be reached.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "arm/inverse_kinematics.hpp"
#include "arm/kinematics.hpp"
#include "device/move_command.hpp"
#include "motion/cartesian_path.hpp"
#include "motion_support.hpp"

namespace armd::motion {
namespace {

using testing::neutral_state;
using testing::shipped_arm;
using testing::shipped_model;
using testing::wire_line;

constexpr double kDown = -std::numbers::pi / 2.0;

arm::Pose down_at(double x, double y, double z) { return {Eigen::Vector3d(x, y, z), kDown, 0.0}; }

ArmState state_at(const arm::Pose& pose) {
    const auto q = arm::solve_ik(shipped_arm(), pose, neutral_state().q);
    EXPECT_TRUE(q.ok()) << q.error().message;
    return ArmState{q.ok() ? q.value() : neutral_state().q, 0.02};
}

Eigen::Vector3d grip_point(const ChannelPulses& pulses) {
    return arm::grip_frame(shipped_arm().geometry, commanded_angles(shipped_arm(), pulses))
        .translation();
}

// The pulses after each step, replayed from the start.
std::vector<ChannelPulses> pulses_after_each_step(const MotionPlan& plan, ChannelPulses now) {
    std::vector<ChannelPulses> out;
    for (const MotionStep& s : plan.steps) {
        for (const arm::ServoTarget& t : s.targets) now[static_cast<std::size_t>(t.channel)] = t.pulse_us;
        out.push_back(now);
    }
    return out;
}

TEST(VerticalLine, KeepsTheGripPointOnTheLineAtAndBetweenEveryWaypoint) {
    const MotionModel model = shipped_model();
    const ArmState from = state_at(down_at(0.20, 0.05, 0.09));
    const auto plan = plan_straight_line(model, from, down_at(0.20, 0.05, 0.025));
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    EXPECT_GE(plan->steps.size(), 7u);   // 65 mm at no more than 10 mm per waypoint

    ChannelPulses before = channel_pulses(shipped_arm(), from).value();
    double last_z = grip_point(before).z();
    for (const ChannelPulses& after : pulses_after_each_step(plan.value(), before)) {
        ChannelPulses halfway{};
        for (std::size_t ch = 0; ch < halfway.size(); ++ch) halfway[ch] = (before[ch] + after[ch]) / 2;
        for (const ChannelPulses& p : {after, halfway}) {
            const Eigen::Vector3d g = grip_point(p);
            EXPECT_NEAR(g.x(), 0.20, 0.001);
            EXPECT_NEAR(g.y(), 0.05, 0.001);
            EXPECT_GE(g.z(), 0.025 - 0.001);
            EXPECT_LE(g.z(), 0.09 + 0.001);
        }
        EXPECT_LT(grip_point(after).z(), last_z);   // straight down, never back up
        last_z = grip_point(after).z();
        before = after;
    }
    EXPECT_NEAR(last_z, 0.025, 0.001);
}

TEST(VerticalLine, MakesEachWaypointOneSynchronisedGroupWithinEveryServosSpeed) {
    const MotionModel model = shipped_model();
    const ArmState from = state_at(down_at(0.22, -0.04, 0.03));
    const auto plan = plan_straight_line(model, from, down_at(0.22, -0.04, 0.10));
    ASSERT_TRUE(plan.ok()) << plan.error().message;

    ChannelPulses before = channel_pulses(shipped_arm(), from).value();
    const auto afters = pulses_after_each_step(plan.value(), before);
    for (std::size_t i = 0; i < plan->steps.size(); ++i) {
        const MotionStep& step = plan->steps[i];
        ASSERT_GT(step.duration_ms, 0);
        int draw = 0;
        for (const arm::ServoTarget& t : step.targets) {
            const auto ch = static_cast<std::size_t>(t.channel);
            EXPECT_EQ(t.speed_us_per_s, 0);   // one T for the group: they start and end together
            const double speed = std::abs(afters[i][ch] - before[ch]) * 1000.0 / step.duration_ms;
            EXPECT_LE(speed, model.channels[ch].speed_us_per_s);
            draw += model.channels[ch].current_ma;
        }
        EXPECT_LE(draw, model.budget_ma);
        EXPECT_LE(wire_line(step).size(), device::kMaxCommandBytes);
        if (i > 0) {
            EXPECT_EQ(step.after, plan->steps[i - 1].channels());
        }
        before = afters[i];
    }
}

TEST(VerticalLine, IsRefusedWholeWhenTheLineLeavesTheArmsReach) {
    // With the shipped wrist (+-90 deg) a gripper pointing down reaches its limit before the arm
    // is stretched out; a wrist that turns further lets the reach end the line instead.
    arm::ArmConfig wide = shipped_arm();
    wide.joints[3].limits = {testing::deg(-135.0), testing::deg(135.0)};
    wide.joints[3].calibration.us_per_rad /= 2.0;
    const MotionModel model = make_motion_model(wide, {}).value();
    const auto q = arm::solve_ik(wide, down_at(0.30, 0.0, 0.10), neutral_state().q);
    ASSERT_TRUE(q.ok()) << q.error().message;
    const auto plan = plan_straight_line(model, ArmState{q.value(), 0.02},
                                         down_at(0.30, 0.0, 0.20));
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().code, "out_of_reach");
    EXPECT_NE(plan.error().message.find("target"), std::string::npos);
}

TEST(VerticalLine, IsRefusedBelowTheWorkSurface) {
    const ArmState from = state_at(down_at(0.20, 0.0, 0.05));
    const auto plan = plan_straight_line(shipped_model(), from, down_at(0.20, 0.0, -0.01));
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().code, "below_table");
}

TEST(VerticalLine, IsRefusedWhereAWaypointNeedsAJointBeyondItsLimits) {
    const ArmState from = state_at(down_at(0.20, 0.0, 0.09));
    arm::ArmConfig narrow = shipped_arm();
    // The wrist may turn only a degree either way: the start is inside, the descent is not.
    arm::JointLimits& wrist = narrow.joints[3].limits;
    wrist = {from.q[3] - testing::deg(1.0), from.q[3] + testing::deg(1.0)};
    const MotionModel model = make_motion_model(narrow, {}).value();
    const auto plan = plan_straight_line(model, from, down_at(0.20, 0.0, 0.03));
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().code, "joint_limit");
}

TEST(VerticalLine, IsRefusedWhenTheJointsMovingTogetherExceedTheBudget) {
    // Shoulder, elbow and wrist move together on the way down: 1565 mA.
    MotionSettings settings;
    settings.budget_a = 1.2;
    const MotionModel model = shipped_model(settings);
    const ArmState from = state_at(down_at(0.20, 0.0, 0.09));
    const auto plan = plan_straight_line(model, from, down_at(0.20, 0.0, 0.03));
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().code, "over_budget");
}

TEST(VerticalLine, OfZeroLengthMovesNothing) {
    const ArmState from = state_at(down_at(0.20, 0.0, 0.09));
    const auto plan = plan_straight_line(shipped_model(), from, down_at(0.20, 0.0, 0.09));
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    EXPECT_TRUE(plan->steps.empty());
}

}  // namespace
}  // namespace armd::motion
