// The shipped poses against the shipped table (config/scenarios/default.json, and the single
// bucket of single-bin.json): every pose puts the arm where the simulator's layout has the thing.
#include <algorithm>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "arm/config_loader.hpp"
#include "arm/kinematics.hpp"
#include "sim/scenario.hpp"
#include "sorting/sorting_config.hpp"

namespace armd::sorting {
namespace {

struct Shipped {
    arm::ArmConfig arm = arm::load_arm_config(ARMD_CONFIG_DIR "/al5d.json").value();
    SortingConfig config = load_sorting_config(ARMD_CONFIG_DIR "/al5d.json", arm).value();
    sim::Scenario table = sim::load_scenario(ARMD_CONFIG_DIR "/scenarios/default.json").value();

    Eigen::Vector2d grip_xy(const TaughtPose& pose) const {
        return arm::grip_frame(arm.geometry, pose.q).translation().head<2>();
    }
    const sim::Bin& bin(const std::string& name) const {
        return *std::ranges::find(table.bins, name, &sim::Bin::name);
    }
    const sim::PlacementArea& area(const std::string& name) const {
        return *std::ranges::find(table.placement_areas, name, &sim::PlacementArea::name);
    }
};

TEST(ShippedLayout, MeasurePoseLooksStraightDownOnTheSortingAreaFromTheBaseline) {
    const Shipped s;
    const arm::Ray ray = arm::sensor_ray(s.arm, s.config.poses.measure.q);
    EXPECT_NEAR(ray.direction.z(), -1.0, 1e-6);
    EXPECT_NEAR((ray.origin_m.head<2>() - s.table.sorting_area.center_m).norm(), 0.0, 0.001);
    EXPECT_NEAR(ray.origin_m.z() - s.arm.geometry.table_z_m, s.config.settings.thresholds.baseline_m, 0.001);
}

TEST(ShippedLayout, BucketsAreOverTheirBins) {
    const Shipped s;
    const auto single = sim::load_scenario(ARMD_CONFIG_DIR "/scenarios/single-bin.json").value();
    EXPECT_TRUE(single.bins.front().contains(s.grip_xy(s.config.poses.bucket)));
    EXPECT_TRUE(s.bin("left").contains(s.grip_xy(s.config.poses.bucket_left)));
    EXPECT_TRUE(s.bin("right").contains(s.grip_xy(s.config.poses.bucket_right)));
}

TEST(ShippedLayout, SlotGridsAreThePlacementAreas) {
    const Shipped s;
    for (const auto& [name, area] : {std::pair{"short", &s.config.poses.area_short},
                                     std::pair{"tall", &s.config.poses.area_tall}}) {
        const auto& table_area = s.area(name);
        ASSERT_EQ(area->grid.slot_count(), table_area.rows * table_area.cols) << name;
        for (int slot = 0; slot < area->grid.slot_count(); ++slot) {
            const Eigen::Vector2d at = s.grip_xy(area->slot0) + area->grid.offset(slot);
            EXPECT_EQ(table_area.slot_at(at), slot) << name << " slot " << slot;
        }
    }
}

}  // namespace
}  // namespace armd::sorting
