#include "sim/scenario.hpp"

#include <gtest/gtest.h>

namespace armd::sim {
namespace {

TEST(Scenario, ReadsTheShippedDefault) {
    const auto s = load_scenario(ARMD_CONFIG_DIR "/scenarios/default.json");
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_NEAR(s->sorting_area.center_m.x(), 0.200, 1e-12);
    EXPECT_EQ(s->bins.size(), 2u);
    EXPECT_EQ(s->placement_areas.front().rows * s->placement_areas.front().cols, 6);
    EXPECT_EQ(s->objects[3].shape, Shape::box);
    EXPECT_NEAR(s->objects[3].width_m(), 0.022, 1e-12);
}

TEST(Scenario, NamesTheRefusedField) {
    const auto s = parse_scenario(R"({"table": {"sorting_area": {"center_mm": [1, 2], "radius_mm": 30}},
        "objects": [{"shape": "cone", "height_mm": 10}]})");
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("objects[0].shape"), std::string::npos) << s.error().message;
}

TEST(Scenario, SlotsFollowTheGrid) {
    PlacementArea area;
    area.origin_m = {0.1, 0.2};
    area.rows = 2;
    area.cols = 3;
    area.pitch_m = {0.04, -0.04};
    EXPECT_TRUE(area.slot_center(4).isApprox(Eigen::Vector2d(0.14, 0.16)));
    EXPECT_EQ(area.slot_at({0.141, 0.161}), 4);
    EXPECT_EQ(area.slot_at({0.12, 0.2}), -1);
}

}  // namespace
}  // namespace armd::sim
