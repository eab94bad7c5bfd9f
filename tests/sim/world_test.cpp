#include "sim/world.hpp"

#include "common/units.hpp"
#include "sim_fixture.hpp"

namespace armd::sim {
namespace {

using namespace testing;

constexpr int kShoulder = 1;

TEST(World, ServoTurnsAtItsRatedSpeed) {
    World world(shipped_arm(), shipped_sensor(), scenario("empty-area"));
    world.command_pulse(kShoulder, 1500);
    world.step(0.001);
    world.command_pulse(kShoulder, 1800);
    // HS-805BB: 0.14 s per 60 degrees at 10 us per degree = 4286 us/s.
    for (int i = 0; i < 35; ++i) world.step(0.001);
    EXPECT_NEAR(world.servos().servo(kShoulder).position_us, 1500 + 4286 * 0.035, 2.0);
    for (int i = 0; i < 50; ++i) world.step(0.001);
    EXPECT_DOUBLE_EQ(world.servos().servo(kShoulder).position_us, 1800);
}

TEST(World, MovingServosDrawTheirCurrentAndThePeakIsKept) {
    World world(shipped_arm(), shipped_sensor(), scenario("empty-area"));
    world.command_pulse(0, 1500);
    world.command_pulse(kShoulder, 1500);
    world.step(0.001);
    world.command_pulse(0, 2000);
    world.command_pulse(kShoulder, 1800);
    world.step(0.01);
    EXPECT_NEAR(world.current_a(), 0.180 + 0.830, 1e-9);
    for (int i = 0; i < 300; ++i) world.step(0.01);
    EXPECT_DOUBLE_EQ(world.current_a(), 0.0);
    EXPECT_NEAR(world.peak_current_a(), 1.010, 1e-9);
}

TEST(World, AJointStallsAtItsEndStopAndStrainsThere) {
    World world(shipped_arm(), shipped_sensor(), scenario("empty-area"));
    // The shoulder's bracket meets the base at 20 degrees: pulse 1500 + (90 - 20) * 10 = 2200.
    world.set_end_stops(kShoulder, 20 * kDeg, 175 * kDeg);
    world.command_pulse(kShoulder, 1500);
    world.step(0.001);
    world.command_pulse(kShoulder, 2300);
    for (int i = 0; i < 300; ++i) world.step(0.001);
    EXPECT_DOUBLE_EQ(world.servos().servo(kShoulder).position_us, 2200);
    EXPECT_NEAR(world.servos().joint_angles(world.arm())[kShoulder], 20 * kDeg, 1e-9);
    EXPECT_NEAR(world.current_a(), 0.830, 1e-9);  // a stalled servo keeps drawing
    // Back inside its travel it follows again, and is still once there.
    world.command_pulse(kShoulder, 2100);
    for (int i = 0; i < 100; ++i) world.step(0.001);
    EXPECT_DOUBLE_EQ(world.servos().servo(kShoulder).position_us, 2100);
    EXPECT_DOUBLE_EQ(world.current_a(), 0.0);
}

TEST(World, LimpServoStaysWhereItIs) {
    World world(shipped_arm(), shipped_sensor(), scenario("empty-area"));
    world.command_pulse(kShoulder, 1700);
    for (int i = 0; i < 100; ++i) world.step(0.01);
    world.command_pulse(kShoulder, 0);
    world.step(0.1);
    EXPECT_DOUBLE_EQ(world.servos().servo(kShoulder).position_us, 1700);
    EXPECT_FALSE(world.servos().servo(kShoulder).moving());
}

TEST(World, FeedsObjectsOneAtATimeOntoTheSortingArea) {
    World world(shipped_arm(), shipped_sensor(), scenario("immediate-feed"));
    world.step(0.01);
    ASSERT_EQ(world.objects().size(), 1u);
    EXPECT_EQ(world.objects()[0].place, Place::sorting_area);
    EXPECT_EQ(world.waiting_objects(), 1u);
    world.step(0.01);
    EXPECT_EQ(world.objects().size(), 1u);
}

TEST(World, SensorSeesTheTopOfAnObject) {
    World world(shipped_arm(), shipped_sensor(), scenario("immediate-feed"));
    pose_world(world, measuring_pose(), world.arm().gripper.calibration.open_us);
    ASSERT_EQ(world.objects().size(), 1u);
    EXPECT_NEAR(world.sample_ir().distance_m, 0.138 - 0.025, 0.001);
}

TEST(World, GraspsWhenClosingOnTheObjectAndDropsItIntoABin) {
    World world(shipped_arm(), shipped_sensor(), scenario("immediate-feed"));
    const auto& cal = world.arm().gripper.calibration;
    world.step(0.01);
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.open_us);
    ASSERT_FALSE(world.held_object());
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.closed_us);
    ASSERT_TRUE(world.held_object());
    // The jaws stop on the 25 mm cylinder, and the stalled servo keeps drawing current.
    EXPECT_NEAR(world.gripper_width_m(), 0.025, 0.0005);
    EXPECT_GT(world.current_a(), 0.0);
    pose_world(world, grip_down_at(0.0, 0.22, 0.10), cal.closed_us);
    EXPECT_NEAR(world.objects()[0].base_center_m.z(), 0.10 - 0.0125, 0.001);
    pose_world(world, grip_down_at(0.0, 0.22, 0.10), cal.open_us);
    EXPECT_FALSE(world.held_object());
    const auto& dropped = world.objects()[0];
    EXPECT_EQ(dropped.place, Place::bin);
    EXPECT_EQ(dropped.location, "left");
    EXPECT_NEAR(dropped.base_center_m.z(), 0.0, 1e-12);
    EXPECT_EQ(world.truth()["objects"][0]["location"], "left");
}

// The scenario's first object as a cylinder of this diameter.
Scenario with_first_cylinder(double diameter_m) {
    Scenario s = scenario("immediate-feed");
    s.objects.front().size_x_m = s.objects.front().size_y_m = diameter_m;
    return s;
}

// The jaws open to 32 mm: a 28 mm cylinder is grasped and, opened again at the bin, falls into it
// (the rule of a commanded opening 4 mm wider than the object held it for ever).
TEST(World, AnObjectNearlyAsWideAsTheJawsIsLetGoWhenTheyOpen) {
    World world(shipped_arm(), shipped_sensor(), with_first_cylinder(0.028));
    const auto& cal = world.arm().gripper.calibration;
    ASSERT_NEAR(cal.open_width_m, 0.032, 1e-9);
    world.step(0.01);
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.open_us);
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.closed_us);
    ASSERT_TRUE(world.held_object());
    EXPECT_NEAR(world.gripper_width_m(), 0.028, 0.0005);
    pose_world(world, grip_down_at(0.0, 0.22, 0.10), cal.closed_us);
    // Half-way open is already clear of it: it falls as the jaws part, not once they are wide.
    const double f = (0.0295 - cal.open_width_m) / (cal.closed_width_m - cal.open_width_m);
    pose_world(world, grip_down_at(0.0, 0.22, 0.10), cal.open_us + f * (cal.closed_us - cal.open_us));
    EXPECT_FALSE(world.held_object());
    EXPECT_EQ(world.objects()[0].place, Place::bin);
    EXPECT_EQ(world.objects()[0].location, "left");
}

// Wider than the open jaws less their play: they cannot straddle it, so they close on nothing and
// it stays on the area; nothing is ever grasped that could not be let go.
TEST(World, AnObjectTheJawsCannotStraddleIsNeverGrasped) {
    World world(shipped_arm(), shipped_sensor(), with_first_cylinder(0.0318));
    const auto& cal = world.arm().gripper.calibration;
    world.step(0.01);
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.open_us);
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.closed_us);
    EXPECT_FALSE(world.held_object());
    EXPECT_EQ(world.objects()[0].place, Place::sorting_area);
}

TEST(World, FeedsTheNextObjectOnlyOnceTheArmHasLetGo) {
    World world(shipped_arm(), shipped_sensor(), scenario("immediate-feed"));
    const auto& cal = world.arm().gripper.calibration;
    world.step(0.01);
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.open_us);
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.closed_us);
    pose_world(world, grip_down_at(0.200, 0.0, 0.10), cal.closed_us);
    ASSERT_TRUE(world.held_object());
    for (int i = 0; i < 100; ++i) world.step(0.01);
    EXPECT_EQ(world.objects().size(), 1u) << "an object was fed while the arm still carried one";
    pose_world(world, grip_down_at(0.0, 0.22, 0.10), cal.closed_us);
    EXPECT_EQ(world.objects().size(), 1u);
    pose_world(world, grip_down_at(0.0, 0.22, 0.10), cal.open_us);
    ASSERT_FALSE(world.held_object());
    world.step(0.01);
    ASSERT_EQ(world.objects().size(), 2u);
    EXPECT_EQ(world.objects()[1].place, Place::sorting_area);
}

TEST(World, MissesAnObjectTheGripPointIsNotAt) {
    World world(shipped_arm(), shipped_sensor(), scenario("immediate-feed"));
    const auto& cal = world.arm().gripper.calibration;
    world.step(0.01);
    pose_world(world, grip_down_at(0.230, 0.0, 0.0125), cal.open_us);
    pose_world(world, grip_down_at(0.230, 0.0, 0.0125), cal.closed_us);
    EXPECT_FALSE(world.held_object());
}

TEST(World, PlacesIntoASlotOfAPlacementArea) {
    World world(shipped_arm(), shipped_sensor(), scenario("immediate-feed"));
    const auto& cal = world.arm().gripper.calibration;
    world.step(0.01);
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.open_us);
    pose_world(world, grip_down_at(0.200, 0.0, 0.0125), cal.closed_us);
    pose_world(world, grip_down_at(0.180, 0.16, 0.04), cal.closed_us);
    pose_world(world, grip_down_at(0.180, 0.16, 0.04), cal.open_us);
    const auto& placed = world.objects()[0];
    EXPECT_EQ(placed.place, Place::slot);
    EXPECT_EQ(placed.location, "short");
    EXPECT_EQ(placed.slot, 1);
}

TEST(World, StuckSensorRepeatsItselfAndNoisySensorSpreads) {
    World world(shipped_arm(), shipped_sensor(), scenario("empty-area"));
    pose_world(world, measuring_pose(), world.arm().gripper.calibration.open_us);
    const auto spread = [&] {
        int lo = 1024, hi = -1;
        for (int i = 0; i < 200; ++i) {
            const int raw = world.sample_ir().raw;
            lo = std::min(lo, raw);
            hi = std::max(hi, raw);
        }
        return hi - lo;
    };
    const int normal = spread();
    world.set_sensor_fault(SensorFault::noisy);
    EXPECT_GT(spread(), 5 * std::max(normal, 1));
    world.set_sensor_fault(SensorFault::stuck);
    EXPECT_EQ(spread(), 0);
}

}  // namespace
}  // namespace armd::sim
