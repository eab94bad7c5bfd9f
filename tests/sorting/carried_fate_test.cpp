// What a job does first about an object an earlier job left in the jaws, for every phase of the
// carry and every state the jaws can be found in.
#include <gtest/gtest.h>

#include "sorting/carried_fate.hpp"

namespace armd::sorting {
namespace {

constexpr double kOpen_m = 0.032;

store::CarriedObject carried(store::CarryPhase phase) {
    store::CarriedObject c;
    c.phase = phase;
    c.release_joints_rad = {1.5708, 1.34, -1.42, -1.49, 0.0};
    if (phase == store::CarryPhase::releasing) c.placed_id = 7;
    return c;
}

// The board at the release point of carried(), its jaws as given (nullopt: limp).
device::DeviceState board(std::optional<double> gripper_width_m) {
    device::DeviceState s;
    const auto q = carried(store::CarryPhase::releasing).release_joints_rad;
    for (std::size_t i = 0; i < q.size(); ++i) s.joint_rad[i] = q[i];
    s.gripper_width_m = gripper_width_m;
    return s;
}

TEST(CarriedFate, APickCutOffIsPutBackWhenHeldAndForgottenOtherwise) {
    const auto picked = carried(store::CarryPhase::picked);
    EXPECT_EQ(carried_fate(picked, board(0.020), kOpen_m), CarriedFate::put_back);
    EXPECT_EQ(carried_fate(picked, board(kOpen_m), kOpen_m), CarriedFate::forget);
    EXPECT_EQ(carried_fate(picked, board(std::nullopt), kOpen_m), CarriedFate::forget);
}

TEST(CarriedFate, ACarryCutOffIsPlacedWhenHeldAndLostWhenTheJawsLetGo) {
    const auto carrying = carried(store::CarryPhase::carrying);
    EXPECT_EQ(carried_fate(carrying, board(0.020), kOpen_m), CarriedFate::place);
    EXPECT_EQ(carried_fate(carrying, board(kOpen_m - 0.0005), kOpen_m), CarriedFate::lost);
    EXPECT_EQ(carried_fate(carrying, board(std::nullopt), kOpen_m), CarriedFate::lost);
}

TEST(CarriedFate, AReleaseCutOffOpensTheJawsOnlyWhereTheRowSaysTheObjectIs) {
    const auto releasing = carried(store::CarryPhase::releasing);
    EXPECT_EQ(carried_fate(releasing, board(0.020), kOpen_m), CarriedFate::release_here);
    EXPECT_EQ(carried_fate(releasing, board(kOpen_m), kOpen_m), CarriedFate::forget);
    EXPECT_EQ(carried_fate(releasing, board(std::nullopt), kOpen_m), CarriedFate::forget);
    auto jogged = board(0.020);
    jogged.joint_rad[0] = 1.5708 - 0.05;
    EXPECT_EQ(carried_fate(releasing, jogged, kOpen_m), CarriedFate::moved);
    auto unknown = board(0.020);
    unknown.joint_rad[2].reset();
    EXPECT_EQ(carried_fate(releasing, unknown, kOpen_m), CarriedFate::moved);
}

}  // namespace
}  // namespace armd::sorting
