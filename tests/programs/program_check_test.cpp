// The check of a program against the shipped arm: a timeline step by step with the pose carried
// from each step to the next, and the first step that cannot run with its reason (limits, reach,
// a keep-out zone crossed between two poses, the table, a straight line from limp servos).
#include <gtest/gtest.h>

#include "arm/config_loader.hpp"
#include "arm/kinematics.hpp"
#include "common/units.hpp"
#include "motion/channel_pulses.hpp"
#include "programs/program_check.hpp"

namespace armd::programs {
namespace {

using nlohmann::json;

const std::filesystem::path kConfig = std::filesystem::path(ARMD_CONFIG_DIR) / "al5d.json";

class ProgramCheckTest : public ::testing::Test {
protected:
    ProgramCheckTest()
        : arm_(arm::load_arm_config(kConfig).value()),
          model_(motion::make_motion_model(arm_, {}).value()),
          config_(sorting::load_sorting_config(kConfig, arm_).value()) {}

    // From the start pose, every servo commanded there.
    CheckStart at_start() const {
        const motion::ArmState start{config_.poses.start.q, config_.poses.start.gripper_width_m};
        return {start, motion::channel_pulses(arm_, start).value()};
    }

    ProgramCheck check(const json& steps, const CheckStart& from) {
        auto parsed = parse_program({{"steps", steps}}, "test");
        EXPECT_TRUE(parsed.ok()) << (parsed ? "" : parsed.error().message);
        program_ = std::move(*parsed);
        const auto flat = flatten(program_);
        return check_program(model_, config_, from, flat);
    }
    ProgramCheck check(const json& steps) { return check(steps, at_start()); }

    static json joints(std::initializer_list<double> deg) { return {{"move_joints", {{"angles_deg", deg}}}}; }

    arm::ArmConfig arm_;
    motion::MotionModel model_;
    sorting::SortingConfig config_;
    Program program_;
};

TEST_F(ProgramCheckTest, ATimelineCarriesThePoseFromStepToStep) {
    const auto result = check(json::array({joints({0, 60, -60, -45, 0}),
                                           {{"move_pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", 120}, {"pitch_deg", -90}, {"path", "line"}}}},
                                           {{"wait", {{"duration_s", 0.5}}}},
                                           {{"gripper", {{"action", "close"}}}}}));
    ASSERT_FALSE(result.failure) << result.failure->error.message;
    ASSERT_EQ(result.steps.size(), 4u);
    double total = 0;
    for (const auto& step : result.steps) {
        EXPECT_NEAR(step.start_s, total, 1e-9) << step.address;
        total += step.duration_s;
        EXPECT_LE(step.peak_ma, result.budget_ma);
        EXPECT_FALSE(step.path_m.empty());
    }
    EXPECT_NEAR(result.duration_s, total, 1e-9);
    // The paper's torque table along the way: some servo holds a real share of its rating, none
    // more than all of it at these poses, and the program's figure is its steps' most.
    EXPECT_GT(result.torque_share, 0.05);
    EXPECT_LE(result.torque_share, 1.0);
    double most = 0;
    for (const auto& step : result.steps) most = std::max(most, step.torque_share);
    EXPECT_EQ(result.torque_share, most);
    EXPECT_GT(result.steps[0].duration_s, 0.1);
    EXPECT_NEAR(result.steps[0].end.q[1], 60 * kDeg, 1e-3);
    // The line ends where it was asked to, from where the joint move left the arm.
    const Eigen::Vector3d grip = arm::grip_frame(arm_.geometry, result.steps[1].end.q).translation();
    EXPECT_NEAR((grip - Eigen::Vector3d(0.200, 0, 0.120)).norm(), 0, 1e-3);
    EXPECT_NEAR((result.steps[1].path_m.back() - grip).norm(), 0, 2e-3);
    EXPECT_NEAR(result.steps[2].duration_s, 0.5, 1e-12);
    EXPECT_NEAR(result.steps[3].end.gripper_width_m, arm_.gripper.calibration.closed_width_m, 1e-9);
    EXPECT_EQ(result.budget_ma, model_.budget_ma);
}

TEST_F(ProgramCheckTest, HalfSpeedTakesAboutTwiceAsLong) {
    const auto full = check(json::array({joints({60, 90, -90, 0, 0})}));
    const auto half = check(json::array({{{"speed", {{"percent", 50}}}}, joints({60, 90, -90, 0, 0})}));
    ASSERT_FALSE(full.failure);
    ASSERT_FALSE(half.failure);
    EXPECT_NEAR(half.steps[1].duration_s / full.steps[0].duration_s, 2.0, 0.15);
}

TEST_F(ProgramCheckTest, TheFirstStepThatCannotRunIsNamedWithItsReason) {
    const auto limit = check(json::array({joints({0, 60, -60, -45, 0}), joints({0, 60, 20, -45, 0}), joints({0, 0, 0, 0, 0})}));
    ASSERT_TRUE(limit.failure);
    EXPECT_EQ(limit.failure->address, "2");
    EXPECT_EQ(limit.failure->error.code, "joint_limit");
    EXPECT_NE(limit.failure->error.message.find("elbow"), std::string::npos) << limit.failure->error.message;
    EXPECT_EQ(limit.steps.size(), 2u) << "the timeline stops at the failing step";

    const auto reach = check(json::array({{{"repeat", {{"times", 2}, {"steps", json::array({
        {{"move_pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", 120}, {"pitch_deg", -90}}}},
        {{"move_pose", {{"x_mm", 600}, {"y_mm", 0}, {"z_mm", 120}, {"pitch_deg", -90}}}}})}}}}}));
    ASSERT_TRUE(reach.failure);
    EXPECT_EQ(reach.failure->address, "1.2");
    EXPECT_EQ(reach.failure->pass, std::vector<int>{1});
    EXPECT_EQ(reach.failure->error.code, "out_of_reach");
}

TEST_F(ProgramCheckTest, AZoneBetweenTwoClearPosesIsCaughtOnThePath) {
    // The hand sweeps an arc at the start pose's height as the base turns from 0 to 60 degrees;
    // the zone stands at 30 degrees on it, clear of both ends.
    const json sweep = json::array({joints({0, 90, -90, 0, 0}), joints({60, 90, -90, 0, 0})});
    ASSERT_FALSE(check(sweep).failure);
    config_.keep_out.zones.push_back({"post", Eigen::Vector3d(0.215, 0.116, 0.150), Eigen::Vector3d(0.255, 0.156, 0.280)});
    const auto result = check(sweep);
    ASSERT_TRUE(result.failure);
    EXPECT_EQ(result.failure->address, "2");
    EXPECT_EQ(result.failure->error.code, "keep_out");
    const auto& context = result.failure->error.context;
    EXPECT_NE(std::find(context.begin(), context.end(), std::pair<std::string, std::string>{"zone", "post"}), context.end());
}

TEST_F(ProgramCheckTest, TheTableIsAZoneToo) {
    // The upper arm level with the shoulder, the forearm pointing 30 degrees down: its far end
    // would be below the table.
    const auto result = check(json::array({joints({0, 0, -30, 0, 0})}));
    ASSERT_TRUE(result.failure);
    EXPECT_EQ(result.failure->error.code, "keep_out");
}

TEST_F(ProgramCheckTest, ASortCycleIsRefusedWhenItsBinIsInAZone) {
    ASSERT_FALSE(check(json::array({{{"sort_cycle", {{"mode", 1}}}}})).failure);
    const arm::JointVector bucket = config_.poses.bucket.q;
    const Eigen::Vector3d grip = arm::grip_frame(arm_.geometry, bucket).translation();
    config_.keep_out.zones.push_back({"bin_lid", grip - Eigen::Vector3d(0.02, 0.02, 0.02), grip + Eigen::Vector3d(0.02, 0.02, 0.02)});
    const auto result = check(json::array({{{"sort_cycle", {{"mode", 1}}}}}));
    ASSERT_TRUE(result.failure);
    EXPECT_EQ(result.failure->error.code, "keep_out");
    EXPECT_NE(result.failure->error.message.find("bucket"), std::string::npos) << result.failure->error.message;
}

TEST_F(ProgramCheckTest, FromLimpServosAJointMoveIsPlannedAndALineIsRefused) {
    CheckStart limp = at_start();
    limp.pulses.fill(0);
    const auto joint_first = check(json::array({joints({0, 60, -60, -45, 0})}), limp);
    EXPECT_FALSE(joint_first.failure) << joint_first.failure->error.message;
    const auto line_first =
        check(json::array({{{"move_pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", 120}, {"pitch_deg", -90}, {"path", "line"}}}}}), limp);
    ASSERT_TRUE(line_first.failure);
    EXPECT_EQ(line_first.failure->error.code, "position_unknown");
}

TEST_F(ProgramCheckTest, ATwoHundredStepProgramChecksWhole) {
    json steps = json::array();
    for (int i = 0; i < 50; ++i) {
        const double base = -60 + 2.4 * i;
        steps.push_back(joints({base, 60, -60, -45, 0}));
        steps.push_back({{"move_pose", {{"x_mm", 180 + i % 5 * 5}, {"y_mm", 0}, {"z_mm", 120}, {"pitch_deg", -90}, {"path", "line"}}}});
        steps.push_back({{"gripper", {{"action", i % 2 ? "open" : "close"}}}});
        steps.push_back({{"wait", {{"duration_s", 0.1}}}});
    }
    const auto result = check(steps);
    ASSERT_FALSE(result.failure) << result.failure->address << ": " << result.failure->error.message;
    EXPECT_EQ(result.steps.size(), 200u);
    EXPECT_GT(result.duration_s, 5.0);
}

}  // namespace
}  // namespace armd::programs
