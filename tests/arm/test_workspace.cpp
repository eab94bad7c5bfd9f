#include <gtest/gtest.h>

#include <sstream>

#include "arm/workspace.hpp"
#include "test_support.hpp"

namespace armd::arm {
namespace {

using testing::shipped_config;

TEST(Workspace, ReachAndHeightStayInsideTheGeometry) {
    const ArmConfig& arm = shipped_config();
    const Geometry& g = arm.geometry;
    const WorkspaceReport r = sample_workspace(arm, 20000, 11);
    const double stretch = g.upper_arm_m + g.forearm_m + g.tool_m;
    EXPECT_EQ(r.samples, 20000);
    EXPECT_GT(r.kept, 10000);
    EXPECT_LT(r.kept, 20000);   // some samples put the arm through the table
    EXPECT_LE(r.max_radius_m, stretch + 1e-12);
    EXPECT_GT(r.max_radius_m, 0.97 * stretch);
    EXPECT_LE(r.max_reach_m, stretch + 1e-12);
    EXPECT_GE(r.z_min_m, g.table_z_m);
    EXPECT_LE(r.z_max_m, g.base_height_m + stretch + 1e-12);
    int banded = 0;
    for (const EnvelopeBand& b : r.envelope) {
        banded += b.points;
        EXPECT_LE(b.radius_min_m, b.radius_max_m);
    }
    EXPECT_EQ(banded, r.kept);
}

TEST(Workspace, SameSeedSameCloudAndTheCsvHoldsIt) {
    const ArmConfig& arm = shipped_config();
    const WorkspaceReport a = sample_workspace(arm, 500, 12);
    const WorkspaceReport b = sample_workspace(arm, 500, 12);
    ASSERT_EQ(a.kept, b.kept);
    EXPECT_EQ(a.points.back().grip_m, b.points.back().grip_m);
    std::ostringstream csv;
    write_cloud_csv(csv, a.points);
    const std::string text = csv.str();
    EXPECT_EQ(text.rfind("base_deg,shoulder_deg,elbow_deg,wrist_deg,wrist_rotate_deg,x_mm,y_mm,z_mm\n", 0), 0u);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), a.kept + 1);
}

}  // namespace
}  // namespace armd::arm
