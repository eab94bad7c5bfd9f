#include <gtest/gtest.h>

#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "arm/paper_torques.hpp"
#include "arm/statics.hpp"
#include "kdl_reference.hpp"
#include "test_support.hpp"

namespace armd::arm {
namespace {

using testing::shipped_config;

TEST(Statics, GravityTorquesAgreeWithKdlInverseDynamics) {
    const ArmConfig& arm = shipped_config();
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> payload(0.0, 0.5);
    for (int n = 0; n < 2000; ++n) {
        const JointVector q = testing::random_any(rng);
        const double kg = n % 4 == 0 ? 0.0 : payload(rng);
        const KDL::Chain chain = testing::kdl_chain(arm, kg);   // the solver keeps a reference
        KDL::ChainIdSolver_RNE rne(chain, KDL::Vector(0, 0, -kGravity_m_per_s2));
        KDL::JntArray zero(kJointCount), reference(kJointCount);
        KDL::Wrenches no_external(kJointCount);
        ASSERT_GE(rne.CartToJnt(testing::to_kdl(q), zero, zero, no_external, reference), 0);
        EXPECT_LE((gravity_torques(arm, q, kg) - reference.data).cwiseAbs().maxCoeff(), 1e-9);
    }
}

TEST(Statics, StretchedShoulderHoldsUpwards) {
    const JointTorques t = gravity_torques(shipped_config(), stretched_pose(), 0.1);
    EXPECT_GT(t[1], 0.0);
    EXPECT_GT(t[2], 0.0);
    EXPECT_NEAR(t[0], 0.0, 1e-12);   // gravity never loads the vertical base axis
    EXPECT_NEAR(t[4], 0.0, 1e-12);   // masses on the roll axis: no moment about it
}

// The paper's printed results (its T1..T5 are the T2..T6 of its formulas), kg·cm.
constexpr double kPrinted[3][5] = {{0.021, 0.207, 0.511, 5.122, 12.25},
                                   {0.3, 0.767, 1.356, 7.84, 16.43},
                                   {0.86, 1.887, 3.04, 13.27, 24.79}};
constexpr double kPayloads_g[3] = {0.0, 100.0, 300.0};

TEST(PaperTorques, PrintedFormulasReproduceTheFiguresThatFollowFromThem) {
    for (int row = 0; row < 3; ++row) {
        const PaperTorques t = paper_torques_kgcm(kPayloads_g[row], PaperFormula::as_printed);
        // T2..T4 match to the paper's rounding (T2 at 0 g is truncated: 0.02198).
        EXPECT_NEAR(t[0], kPrinted[row][0], 0.0021) << "T2 at " << kPayloads_g[row] << " g";
        EXPECT_NEAR(t[1], kPrinted[row][1], 0.0006) << "T3";
        EXPECT_NEAR(t[2], kPrinted[row][2], 0.007) << "T4";
        // T5 is 0.12 kg·cm above the print at every load, T6 3.36 to 3.37 below it.
        EXPECT_NEAR(t[3] - kPrinted[row][3], 0.12, 0.01) << "T5";
        EXPECT_NEAR(kPrinted[row][4] - t[4], 3.36, 0.01) << "T6";
    }
}

TEST(PaperTorques, ExactValuesOfThePaperFormulas) {
    const PaperTorques empty = paper_torques_kgcm(0.0, PaperFormula::as_printed);
    EXPECT_NEAR(empty[0], 0.02198, 1e-12);
    EXPECT_NEAR(empty[4], 8.888117, 1e-9);
    EXPECT_NEAR(empty[3], 5.242497, 1e-9);
    EXPECT_NEAR(paper_torques_kgcm(0.0, PaperFormula::corrected)[3], 3.983977, 1e-9);
    // Payload increments are the lever arms: 100 g at L1..L5 = 41.78 cm costs the shoulder 4.178.
    EXPECT_NEAR(paper_torques_kgcm(100.0, PaperFormula::as_printed)[4] - empty[4], 4.178, 1e-9);
}

// Our model, given the paper's own lengths, is its corrected formulas in the stretched pose.
TEST(PaperTorques, ModelWithThePapersLengthsMatchesTheCorrectedFormulas) {
    ArmConfig arm = shipped_config();
    arm.geometry.upper_arm_m = 0.146;
    arm.geometry.forearm_m = 0.1873;
    arm.joints[1].masses = {{"W5", 0.031, 0.073}, {"A5", 0.123, 0.146}};
    arm.joints[2].masses = {{"W4", 0.024, 0.09365}, {"A4", 0.0622, 0.1873}};
    for (double payload_g : kPayloads_g) {
        const JointTorques t = gravity_torques(arm, stretched_pose(), payload_g / 1000.0) * kKgCmPerNm;
        const PaperTorques paper = paper_torques_kgcm(payload_g, PaperFormula::corrected);
        EXPECT_NEAR(t[1], paper[4], 1e-9) << "shoulder at " << payload_g << " g";
        EXPECT_NEAR(t[2], paper[3], 1e-9) << "elbow";
        EXPECT_NEAR(t[3], paper[2], 1e-9) << "wrist";
    }
}

TEST(Statics, MaxPayloadBringsTheLimitingServoExactlyToItsRating) {
    const ArmConfig& arm = shipped_config();
    std::mt19937_64 rng(9);
    int checked = 0;
    for (int n = 0; n < 500; ++n) {
        const JointVector q = testing::random_in_limits(arm, rng);
        const auto limit = max_payload(arm, q);
        if (!limit.ok()) {
            EXPECT_EQ(limit.error().code, "overloaded");
            continue;
        }
        ASSERT_GE(limit->limiting_joint, 0);
        const auto loads = torque_loads(arm, q, limit->max_payload_kg);
        const auto& limiting = loads[static_cast<std::size_t>(limit->limiting_joint)];
        EXPECT_NEAR(std::abs(limiting.torque_nm), limiting.rated_nm, 1e-9);
        for (const TorqueLoad& l : loads) EXPECT_LE(std::abs(l.torque_nm), l.rated_nm + 1e-9);
        ++checked;
    }
    EXPECT_GT(checked, 400);
    const auto stretched = max_payload(arm, stretched_pose());
    ASSERT_TRUE(stretched.ok());
    EXPECT_EQ(stretched->limiting_joint, static_cast<int>(JointId::elbow));
    EXPECT_NEAR(stretched->max_payload_kg, 0.339, 0.001);
}

}  // namespace
}  // namespace armd::arm
