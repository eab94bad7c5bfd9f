// Pick and place legs composed into plans an executor can run on the device's events, checked by
// replaying them the way the firmware would, with the link's latency thrown in.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "arm/kinematics.hpp"
#include "motion/pick_place.hpp"
#include "motion_support.hpp"

namespace armd::motion {
namespace {

using testing::execute;
using testing::neutral_state;
using testing::shipped_arm;
using testing::shipped_model;

PickTarget tall_object() {
    return PickTarget{Eigen::Vector3d(0.20, 0.0, 0.05), 0.025, 0.04, 0.020, 0.0};
}

ChannelPulses pulses(const ArmState& s) { return channel_pulses(shipped_arm(), s).value(); }

TEST(PlanPick, EndsAboveTheObjectWithTheJawsClosedToTheGripWidth) {
    const auto plan = plan_pick(shipped_model(), neutral_state(), tall_object());
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    const Eigen::Vector3d g = arm::grip_frame(shipped_arm().geometry, plan->end.q).translation();
    EXPECT_NEAR((g - Eigen::Vector3d(0.20, 0.0, 0.09)).norm(), 0.0, 1e-6);
    EXPECT_DOUBLE_EQ(plan->end.gripper_width_m, 0.020);
}

TEST(PlanPick, RunsOnEventsWithinTheBudgetAndNeverCutsARampShort) {
    const MotionModel model = shipped_model();
    const auto plan = plan_pick(model, neutral_state(), tall_object());
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> latency(0.0, 0.05);
    for (int trial = 0; trial < 20; ++trial) {
        const auto run = execute(model, plan.value(), pulses(neutral_state()),
                                 [&] { return latency(rng); });
        EXPECT_LE(run.peak_ma, model.budget_ma);
        EXPECT_FALSE(run.replaced_a_ramp);
        EXPECT_EQ(run.end_pulses, pulses(plan->end));
    }
}

TEST(PlanPick, ExpectsTheOffsetsAnInstantExecutorWouldSee) {
    const MotionModel model = shipped_model();
    const auto plan = plan_pick(model, neutral_state(), tall_object());
    ASSERT_TRUE(plan.ok());
    const auto run = execute(model, plan.value(), pulses(neutral_state()));
    ASSERT_EQ(run.start_s.size(), plan->steps.size());
    for (std::size_t i = 0; i < plan->steps.size(); ++i) {
        EXPECT_NEAR(run.start_s[i], plan->steps[i].start_s, 1e-9) << "step " << i;
        EXPECT_NEAR(run.step_finish_s[i], plan->steps[i].finish_s, 1e-9) << "step " << i;
    }
    EXPECT_NEAR(run.finish_s, plan->duration_s(), 1e-9);
}

TEST(PlanPick, ClosesTheJawsOnlyOnceTheDescentHasStopped) {
    const MotionModel model = shipped_model();
    ArmState from = neutral_state();
    from.gripper_width_m = 0.0;   // the jaws must open on the way there
    const auto plan = plan_pick(model, from, tall_object());
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    const int gripper = shipped_arm().gripper.channel;
    int gripper_steps = 0;
    for (std::size_t i = 0; i < plan->steps.size(); ++i) {
        const MotionStep& s = plan->steps[i];
        if (!s.channels().test(static_cast<std::size_t>(gripper))) continue;
        ++gripper_steps;
        if (gripper_steps == 2) {   // the grasp: after everything before it has come to rest
            for (std::size_t k = 0; k < i; ++k) EXPECT_LE(plan->steps[k].finish_s, s.start_s);
            EXPECT_TRUE((plan->steps[i - 1].channels() & ~s.after).none());
        }
    }
    EXPECT_EQ(gripper_steps, 2);   // opened on the way above the object, closed at the bottom
}

TEST(PlanPick, RefusesAnObjectOutOfReachBeforeAnyMotion) {
    PickTarget far = tall_object();
    far.object_top_m = Eigen::Vector3d(0.45, 0.0, 0.05);
    const auto plan = plan_pick(shipped_model(), neutral_state(), far);
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().code, "out_of_reach");
    EXPECT_NE(plan.error().message.find("above object"), std::string::npos);
}

TEST(PlanPick, RefusesAGraspAboveTheObjectsTop) {
    PickTarget t = tall_object();
    t.grasp_height_m = 0.06;
    const auto plan = plan_pick(shipped_model(), neutral_state(), t);
    ASSERT_FALSE(plan.ok());
    EXPECT_EQ(plan.error().code, "invalid_target");
}

TEST(PlanPlace, DropsFromTheApproachWhenThereIsNoClearance) {
    const MotionModel model = shipped_model();
    ArmState holding = neutral_state();
    holding.gripper_width_m = 0.020;
    const PlaceTarget bucket{Eigen::Vector3d(0.0, 0.20, 0.12), 0.0, 0.032, 0.0};
    const auto plan = plan_place(model, holding, bucket);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    ASSERT_FALSE(plan->steps.empty());
    const MotionStep& last = plan->steps.back();
    EXPECT_EQ(last.channels(), arm::ChannelSet().set(4));   // the release is the last thing
    const Eigen::Vector3d g = arm::grip_frame(shipped_arm().geometry, plan->end.q).translation();
    EXPECT_NEAR((g - bucket.release_m).norm(), 0.0, 1e-6);
    const auto run = execute(model, plan.value(), pulses(holding));
    EXPECT_LE(run.peak_ma, model.budget_ma);
}

TEST(PlanPlace, LowersStraightDownOntoThePlacementPointAndRisesAgain) {
    const MotionModel model = shipped_model();
    ArmState holding = neutral_state();
    holding.gripper_width_m = 0.020;
    const PlaceTarget slot{Eigen::Vector3d(0.15, -0.15, 0.03), 0.05, 0.030, 0.0};
    const auto plan = plan_place(model, holding, slot);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    const Eigen::Vector3d g = arm::grip_frame(shipped_arm().geometry, plan->end.q).translation();
    EXPECT_NEAR((g - Eigen::Vector3d(0.15, -0.15, 0.08)).norm(), 0.0, 1e-6);
    EXPECT_DOUBLE_EQ(plan->end.gripper_width_m, 0.030);
    const auto run = execute(model, plan.value(), pulses(holding));
    EXPECT_FALSE(run.replaced_a_ramp);
    EXPECT_LE(run.peak_ma, model.budget_ma);
}

}  // namespace
}  // namespace armd::motion
