#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "arm/jacobian.hpp"
#include "arm/kinematics.hpp"
#include "common/units.hpp"
#include "kdl_reference.hpp"
#include "test_support.hpp"

namespace armd::arm {
namespace {

using testing::rotation_error;
using testing::shipped_config;

TEST(ForwardKinematics, AgreesWithKdlOnEveryFrameAndJointPointForTenThousandConfigurations) {
    const ArmConfig& arm = shipped_config();
    const KDL::Chain chain = testing::kdl_chain(arm, 0.0);
    KDL::ChainFkSolverPos_recursive kdl_fk(chain);
    std::mt19937_64 rng(2);
    double worst_position = 0.0, worst_rotation = 0.0;
    for (int n = 0; n < 10000; ++n) {
        const JointVector q = testing::random_any(rng);
        const LinkFrames frames = link_frames(arm.geometry, q);
        for (int seg = 1; seg <= kJointCount; ++seg) {
            KDL::Frame reference;
            ASSERT_GE(kdl_fk.JntToCart(testing::to_kdl(q), reference, seg), 0);
            const Eigen::Isometry3d ref = testing::from_kdl(reference);
            worst_position = std::max(
                worst_position, (frames[seg].translation() - ref.translation()).norm());
            worst_rotation =
                std::max(worst_rotation, rotation_error(frames[seg].linear(), ref.linear()));
        }
        const Eigen::Isometry3d closed = grip_frame(arm.geometry, q);
        worst_position =
            std::max(worst_position, (closed.translation() - frames[5].translation()).norm());
        worst_rotation = std::max(worst_rotation, rotation_error(closed.linear(), frames[5].linear()));
        const auto points = joint_points(arm.geometry, q);
        for (const auto& [point, frame] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 5}}) {
            worst_position = std::max(worst_position, (points[static_cast<std::size_t>(point)] -
                                                       frames[static_cast<std::size_t>(frame)].translation()).norm());
        }
    }
    EXPECT_LE(worst_position, 1e-9);
    EXPECT_LE(worst_rotation, 1e-9);
}

TEST(ForwardKinematics, AllZeroIsTheArmStretchedOutForward) {
    const Geometry& g = shipped_config().geometry;
    const Eigen::Isometry3d grip = grip_frame(g, JointVector::Zero());
    const double reach = g.upper_arm_m + g.forearm_m + g.tool_m;
    EXPECT_LE((grip.translation() - Eigen::Vector3d(reach, 0, g.base_height_m)).norm(), 1e-12);
    EXPECT_LE((grip.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);   // approach
    EXPECT_LE((grip.linear().col(0) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);   // sensor side up
}

TEST(ForwardKinematics, PositiveAnglesTurnTheWayTheDocsSay) {
    const Geometry& g = shipped_config().geometry;
    const JointVector ready = (JointVector() << 0, 90 * kDeg, -90 * kDeg, 0, 0).finished();
    const LinkFrames frames = link_frames(g, ready);
    // Upper arm vertical, forearm and gripper horizontal forward.
    EXPECT_LE((frames[2].translation() - Eigen::Vector3d(0, 0, g.base_height_m + g.upper_arm_m)).norm(), 1e-12);
    EXPECT_LE((frames[5].translation() -
               Eigen::Vector3d(g.forearm_m + g.tool_m, 0, g.base_height_m + g.upper_arm_m))
                  .norm(),
              1e-12);
    JointVector turned = ready;
    turned[0] = 10 * kDeg;
    EXPECT_GT(grip_frame(g, turned).translation().y(), 0.0);   // base: towards +y, seen from above
    JointVector raised = JointVector::Zero();
    raised[1] = 10 * kDeg;
    EXPECT_GT(grip_frame(g, raised).translation().z(), g.base_height_m);   // shoulder: up
    JointVector tilted = JointVector::Zero();
    tilted[3] = 10 * kDeg;
    EXPECT_GT(grip_frame(g, tilted).linear()(2, 2), 0.0);   // wrist: approach tilts up
}

TEST(ForwardKinematics, SensorLooksAlongTheApproachFromAboveTheGripper) {
    const ArmConfig& arm = shipped_config();
    const JointVector down = (JointVector() << 0, 90 * kDeg, -90 * kDeg, -90 * kDeg, 0).finished();
    const Ray ray = sensor_ray(arm, down);
    const Eigen::Isometry3d grip = grip_frame(arm.geometry, down);
    EXPECT_LE((ray.direction - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
    EXPECT_LE((ray.origin_m - grip * arm.sensor_mount.origin_m).norm(), 1e-12);
    EXPECT_GT(ray.origin_m.z(), grip.translation().z());   // behind the grip point, looking down
}

TEST(ForwardKinematics, PoseRoundTripsThroughItsFrame) {
    const Geometry& g = shipped_config().geometry;
    std::mt19937_64 rng(3);
    for (int n = 0; n < 1000; ++n) {
        const Eigen::Isometry3d frame = grip_frame(g, testing::random_any(rng));
        const Eigen::Isometry3d back = frame_from_pose(pose_from_frame(frame));
        EXPECT_LE((back.translation() - frame.translation()).norm(), 1e-12);
        EXPECT_LE(rotation_error(back.linear(), frame.linear()), 1e-12);
    }
}

TEST(Jacobian, AgreesWithKdl) {
    const ArmConfig& arm = shipped_config();
    const KDL::Chain chain = testing::kdl_chain(arm, 0.0);
    KDL::ChainJntToJacSolver kdl_jac(chain);
    std::mt19937_64 rng(4);
    for (int n = 0; n < 1000; ++n) {
        const JointVector q = testing::random_any(rng);
        KDL::Jacobian reference(kJointCount);
        ASSERT_GE(kdl_jac.JntToJac(testing::to_kdl(q), reference), 0);
        EXPECT_LE((jacobian(arm.geometry, q) - reference.data).cwiseAbs().maxCoeff(), 1e-9);
    }
}

}  // namespace
}  // namespace armd::arm
