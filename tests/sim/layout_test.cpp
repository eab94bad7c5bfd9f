// The shipped layout against the shipped arm: the paper's 13.8 cm over the empty sorting area,
// and every place the sort modes go to is reachable pointing down.
#include "sim_fixture.hpp"

namespace armd::sim {
namespace {

using namespace testing;

TEST(Layout, MeasuringPoseReadsAboutThirteenPointEightCentimetresWhenEmpty) {
    World world(shipped_arm(), shipped_sensor(), scenario("empty-area"));
    pose_world(world, measuring_pose(), world.arm().gripper.calibration.open_us);
    const auto ir = world.sample_ir();
    EXPECT_NEAR(ir.distance_m, 0.138, 0.001);
    const auto reading = shipped_sensor().distance_from_raw(ir.raw);
    EXPECT_NEAR(reading.distance_m, 0.138, 0.006);
}

TEST(Layout, MeasuringRayFallsInsideTheSortingArea) {
    World world(shipped_arm(), shipped_sensor(), scenario("default"));
    pose_world(world, measuring_pose(), world.arm().gripper.calibration.open_us);
    const auto ray = world.sensor_ray();
    const double t = -ray.origin_m.z() / ray.direction.z();
    const Eigen::Vector3d hit = ray.origin_m + t * ray.direction;
    EXPECT_TRUE(scenario("default").sorting_area.contains(hit.head<2>()));
}

TEST(Layout, BinsSlotsAndTheAreaAreReachablePointingDown) {
    const auto arm = shipped_arm();
    const auto s = scenario("default");
    arm::JointVector start = arm::JointVector::Zero();
    start[1] = M_PI / 2;
    start[2] = -M_PI / 2;
    const auto reachable = [&](const Eigen::Vector2d& xy, double z) {
        return arm::solve_ik(arm, grip_down_at(xy.x(), xy.y(), z), start).ok();
    };
    EXPECT_TRUE(reachable(s.sorting_area.center_m, 0.0125));  // a short object's grasp height
    for (const auto& bin : s.bins) EXPECT_TRUE(reachable(bin.center_m, 0.10)) << bin.name;
    for (const auto& area : s.placement_areas) {
        for (int slot = 0; slot < area.rows * area.cols; ++slot)
            EXPECT_TRUE(reachable(area.slot_center(slot), 0.04)) << area.name << " " << slot;
    }
}

}  // namespace
}  // namespace armd::sim

namespace armd::sim {
namespace {

// The taught measuring pose in config/al5d.json ("poses") agrees with the layout.
TEST(Layout, ConfiguredMeasurePoseReadsTheEmptyArea) {
    std::ifstream in(ARMD_CONFIG_DIR "/al5d.json");
    const auto config = nlohmann::json::parse(in);
    ASSERT_TRUE(config.contains("poses") && config["poses"].contains("measure"));
    World world(testing::shipped_arm(), testing::shipped_sensor(), testing::scenario("empty-area"));
    const auto degrees = config["poses"]["measure"]["joints_deg"].get<std::vector<double>>();
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& joint = world.arm().joints[static_cast<std::size_t>(i)];
        world.command_pulse(joint.channel,
                            arm::pulse_for_angle(joint.calibration, degrees[static_cast<std::size_t>(i)] * M_PI / 180).value());
    }
    for (int i = 0; i < 300; ++i) world.step(0.01);
    EXPECT_NEAR(world.sample_ir().distance_m, 0.138, 0.002);
}

}  // namespace
}  // namespace armd::sim
