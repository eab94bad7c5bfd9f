#include <gtest/gtest.h>

#include <numbers>

#include "arm/inverse_kinematics.hpp"
#include "arm/kinematics.hpp"
#include "common/units.hpp"
#include "test_support.hpp"

namespace armd::arm {
namespace {

using testing::rotation_error;
using testing::shipped_config;

bool clears_table(const Geometry& g, const JointVector& q) {
    const LinkFrames f = link_frames(g, q);
    return std::min({f[2].translation().z(), f[3].translation().z(), f[5].translation().z()}) >=
           g.table_z_m;
}

double frame_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return std::max((a.translation() - b.translation()).norm(),
                    rotation_error(a.linear(), b.linear()));
}

TEST(InverseKinematics, ReproducesOneHundredThousandReachableTargets) {
    const ArmConfig& arm = shipped_config();
    std::mt19937_64 rng(5);
    int solved = 0, tried = 0, original_found = 0;
    double worst = 0.0;
    while (tried < 100000) {
        const JointVector q = testing::random_in_limits(arm, rng);
        if (!clears_table(arm.geometry, q)) continue;
        ++tried;
        const Eigen::Isometry3d target = grip_frame(arm.geometry, q);
        const JointVector current = testing::random_in_limits(arm, rng);
        const auto candidates = ik_candidates(arm, pose_from_frame(target));
        ASSERT_TRUE(candidates.ok()) << candidates.error().message;
        const auto chosen = choose_solution(candidates.value(), current);
        ASSERT_TRUE(chosen.ok()) << chosen.error().message;
        const IkSolution& s = candidates.value()[static_cast<std::size_t>(chosen.value())];
        EXPECT_TRUE(s.usable());
        worst = std::max(worst, frame_error(grip_frame(arm.geometry, s.q), target));
        ++solved;
        for (const IkSolution& c : candidates.value()) {
            if ((c.q - q).cwiseAbs().maxCoeff() < 1e-7) {
                ++original_found;
                break;
            }
        }
    }
    EXPECT_EQ(solved, tried);
    EXPECT_EQ(original_found, tried);   // the configuration the target came from is a candidate
    EXPECT_LE(worst, 1e-9);
}

TEST(InverseKinematics, EveryCandidateReachesTheTargetEvenOutsideTheLimits) {
    const ArmConfig& arm = shipped_config();
    std::mt19937_64 rng(6);
    for (int n = 0; n < 5000; ++n) {
        const Eigen::Isometry3d target = grip_frame(arm.geometry, testing::random_any(rng));
        if (target.translation().z() < arm.geometry.table_z_m) continue;
        const auto candidates = ik_candidates(arm, pose_from_frame(target));
        ASSERT_TRUE(candidates.ok());
        for (const IkSolution& c : candidates.value()) {
            EXPECT_LE(frame_error(grip_frame(arm.geometry, c.q), target), 1e-9);
            for (int i = 0; i < kJointCount; ++i) EXPECT_TRUE(std::isfinite(c.q[i]));
        }
    }
}

TEST(InverseKinematics, ChoosesTheSolutionNearestTheCurrentConfiguration) {
    const ArmConfig& arm = shipped_config();
    const JointVector q = (JointVector() << 20 * kDeg, 60 * kDeg, -70 * kDeg, -30 * kDeg, 10 * kDeg).finished();
    const Pose target = grip_pose(arm.geometry, q);
    const auto solved = solve_ik(arm, target, q);
    ASSERT_TRUE(solved.ok());
    EXPECT_LE((solved.value() - q).cwiseAbs().maxCoeff(), 1e-9);
    const auto candidates = ik_candidates(arm, target).value();
    EXPECT_TRUE(candidates[0].elbow_up && !candidates[0].base_flipped);
    EXPECT_TRUE(!candidates[1].elbow_up && !candidates[1].base_flipped);
    EXPECT_TRUE(candidates[2].elbow_up && candidates[2].base_flipped);
    EXPECT_FALSE(candidates[1].within_limits);   // the elbow cannot bend the positive way
}

// Targets scattered through and around the workspace: each is either solved exactly or refused
// for the reason an independent check gives.
TEST(InverseKinematics, RefusesUnreachableTargetsWithTheRightReason) {
    const ArmConfig& arm = shipped_config();
    const Geometry& g = arm.geometry;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coord(-0.6, 0.6), angle(-std::numbers::pi, std::numbers::pi);
    int counts[4] = {0, 0, 0, 0};   // below_table, out_of_reach, joint_limit, solved
    for (int n = 0; n < 20000; ++n) {
        Pose target;
        target.position_m = {coord(rng), coord(rng), coord(rng)};
        target.pitch_rad = angle(rng);
        target.roll_rad = angle(rng);
        const auto solved = solve_ik(arm, target, JointVector::Zero());
        const double r = std::hypot(target.position_m.x(), target.position_m.y());
        const double wrist = std::hypot(r - g.tool_m * std::cos(target.pitch_rad),
                                        target.position_m.z() - g.base_height_m -
                                            g.tool_m * std::sin(target.pitch_rad));
        if (target.position_m.z() < g.table_z_m) {
            ASSERT_FALSE(solved.ok());
            EXPECT_EQ(solved.error().code, "below_table");
            ++counts[0];
        } else if (wrist > g.upper_arm_m + g.forearm_m || wrist < g.forearm_m - g.upper_arm_m) {
            ASSERT_FALSE(solved.ok());
            EXPECT_EQ(solved.error().code, "out_of_reach");
            ++counts[1];
        } else if (!solved.ok()) {
            EXPECT_TRUE(solved.error().code == "joint_limit" || solved.error().code == "below_table")
                << solved.error().code;
            const auto candidates = ik_candidates(arm, target);
            for (const IkSolution& c : candidates.value()) EXPECT_FALSE(c.usable());
            ++counts[2];
        } else {
            EXPECT_LE((grip_frame(g, solved.value()) .translation() - target.position_m).norm(), 1e-9);
            ++counts[3];
        }
    }
    for (int c : counts) EXPECT_GT(c, 100);   // every branch was exercised
}

TEST(InverseKinematics, NamedRefusals) {
    const ArmConfig& arm = shipped_config();
    const JointVector ready = (JointVector() << 0, 90 * kDeg, -90 * kDeg, 0, 0).finished();
    Pose behind;
    behind.position_m = {-0.2, 0.0, 0.1};
    behind.pitch_rad = -90 * kDeg;
    EXPECT_EQ(solve_ik(arm, behind, ready).error().code, "joint_limit");
    Pose far;
    far.position_m = {0.9, 0.0, 0.1};
    EXPECT_EQ(solve_ik(arm, far, ready).error().code, "out_of_reach");
    Pose under;
    under.position_m = {0.2, 0.0, -0.01};
    EXPECT_EQ(solve_ik(arm, under, ready).error().code, "below_table");
    Pose on_axis;
    on_axis.position_m = {0.0, 0.0, 0.3};
    on_axis.pitch_rad = 90 * kDeg;
    EXPECT_EQ(solve_ik(arm, on_axis, ready).error().code, "singular");
    // Reachable by the joints, but only with the wrist under the table surface.
    const JointVector wrist_under = (JointVector() << 0, 10 * kDeg, -60 * kDeg, 90 * kDeg, 0).finished();
    const Pose low = grip_pose(arm.geometry, wrist_under);
    ASSERT_GT(low.position_m.z(), arm.geometry.table_z_m);
    EXPECT_EQ(solve_ik(arm, low, ready).error().code, "below_table");
}

}  // namespace
}  // namespace armd::arm
