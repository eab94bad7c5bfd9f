// Keep-out zones: the capsule–box distance against brute force, poses refused by zone and link,
// the table, the sampling rule (a plan that passes keeps the body clear at every instant, a
// zone thinner than the margin included), the jog's clear angle and the zones refused outright.
#include <gtest/gtest.h>

#include <random>

#include "arm/kinematics.hpp"
#include "motion/joint_move.hpp"
#include "device/move_command.hpp"
#include "motion/keep_out.hpp"
#include "motion/keep_out_path.hpp"
#include "motion_support.hpp"

namespace armd::motion {
namespace {

using testing::deg;
using testing::neutral_state;
using testing::shipped_arm;
using testing::shipped_model;

const arm::Geometry& geometry() { return shipped_arm().geometry; }

std::string context(const Error& error, const std::string& name) {
    for (const auto& [key, value] : error.context) {
        if (key == name) return value;
    }
    return {};
}

// A box of half-size `half` (metres) around p.
KeepOutZone zone_around(std::string name, const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
    return {std::move(name), p - half, p + half};
}

ChannelPulses pulses_of(const ArmState& state) {
    auto pulses = channel_pulses(shipped_arm(), state);
    EXPECT_TRUE(pulses.ok());
    return pulses.ok() ? *pulses : ChannelPulses{};
}

// The least distance from the body (radii alone, no margin) to any zone at q, by dense sampling.
double body_clearance(const KeepOut& k, const arm::JointVector& q) {
    double least = 1e9;
    const auto capsules = body_capsules(geometry(), k.body, q);
    for (std::size_t i = 1; i < capsules.size(); ++i) {
        for (const auto& zone : k.zones)
            least = std::min(least, segment_box_distance(capsules[i].a, capsules[i].b, zone.min_m, zone.max_m) -
                                        capsules[i].radius_m);
    }
    return least;
}

TEST(KeepOutGeometry, SegmentToBoxDistanceMatchesDenseSampling) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coordinate(-0.3, 0.3);
    const auto point = [&] { return Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng)); };
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::Vector3d a = point(), b = point(), c = point();
        const Eigen::Vector3d half(0.02 + std::abs(coordinate(rng)) / 4, 0.02, 0.05);
        double sampled = 1e9;
        for (int i = 0; i <= 20000; ++i) {
            const Eigen::Vector3d p = a + (b - a) * (i / 20000.0);
            sampled = std::min(sampled, (p.cwiseMax(c - half).cwiseMin(c + half) - p).norm());
        }
        const double searched = segment_box_distance(a, b, c - half, c + half);
        EXPECT_LE(searched, sampled + 1e-12) << "trial " << trial;
        EXPECT_NEAR(searched, sampled, 1e-4) << "trial " << trial;
    }
}

TEST(KeepOutPose, AZoneAtTheForearmIsRefusedNamingItAndTheLink) {
    KeepOut k;
    const arm::JointVector q = neutral_state().q;
    const auto capsules = body_capsules(geometry(), k.body, q);
    const Eigen::Vector3d middle = (capsules[2].a + capsules[2].b) / 2;
    // A box whose bottom face lies just within reach of the forearm's body and margin, then just beyond.
    const double reach = k.body.forearm_m + k.margin_m;
    for (const double gap : {reach - 0.001, reach + 0.001}) {
        k.zones = {{"lamp", middle + Eigen::Vector3d(-0.01, -0.01, gap), middle + Eigen::Vector3d(0.01, 0.01, gap + 0.05)}};
        const auto checked = check_pose(geometry(), k, q);
        if (gap < reach) {
            ASSERT_FALSE(checked.ok());
            EXPECT_EQ(checked.error().code, "keep_out");
            EXPECT_EQ(context(checked.error(), "zone"), "lamp");
            EXPECT_EQ(context(checked.error(), "link"), "forearm");
            EXPECT_NE(checked.error().message.find("\"lamp\""), std::string::npos) << checked.error().message;
        } else {
            EXPECT_TRUE(checked.ok()) << checked.error().message;
        }
    }
}

TEST(KeepOutPose, TheLinksKeepOffTheTable) {
    KeepOut k;
    arm::JointVector q = neutral_state().q;
    EXPECT_TRUE(check_pose(geometry(), k, q).ok());
    // The upper arm laid flat and the forearm sloping down from the elbow to just above the
    // table, the hand turned up away from it: the forearm's body reaches the table.
    q << deg(0), deg(0), deg(-20), deg(90), deg(0);
    arm::JointVector turned = q;
    turned[3] = deg(-90);
    const auto lowest_hand = [&](const arm::JointVector& at) {
        const auto hand = body_capsules(geometry(), k.body, at)[3];
        return std::min(hand.a.z(), hand.b.z());
    };
    if (lowest_hand(turned) > lowest_hand(q)) q = turned;
    auto low = check_pose(geometry(), k, q);
    ASSERT_FALSE(low.ok());
    EXPECT_EQ(context(low.error(), "zone"), "table");
    EXPECT_EQ(context(low.error(), "link"), "forearm");
    EXPECT_NE(low.error().message.find("within 25 mm of the table"), std::string::npos) << low.error().message;
    k.table = false;
    EXPECT_TRUE(check_pose(geometry(), k, q).ok()) << "with the table off, nothing else is in the way";
}

TEST(KeepOutPose, ZonesThatHoldTheBaseOrAreMalformedAreRefused) {
    KeepOut k;
    k.zones = {{"post", {0.02, -0.02, 0.0}, {0.06, 0.02, 0.3}}};
    EXPECT_EQ(validate_keep_out(geometry(), k).error().code, "invalid_keep_out");
    k.zones = {{"a", {0.3, 0.1, 0.0}, {0.35, 0.15, 0.1}}, {"a", {0.3, -0.15, 0.0}, {0.35, -0.1, 0.1}}};
    EXPECT_EQ(validate_keep_out(geometry(), k).error().code, "invalid_keep_out");
    k.zones = {{"flat", {0.3, 0.1, 0.1}, {0.35, 0.15, 0.1}}};
    EXPECT_EQ(validate_keep_out(geometry(), k).error().code, "invalid_keep_out");
    k.zones = {{"bin", {0.3, 0.1, 0.0}, {0.35, 0.15, 0.1}}};
    EXPECT_TRUE(validate_keep_out(geometry(), k).ok());
    k.margin_m = 0.0;
    EXPECT_EQ(validate_keep_out(geometry(), k).error().code, "invalid_keep_out");
}

// A sheet 1 mm thick, a tenth of the margin, standing across the base's swing: every point of
// the hand crosses it between two of the plan's breakpoints, so only the sampling can catch it.
TEST(KeepOutPlan, ASheetThinnerThanTheMarginCannotBeCrossedBetweenSamples) {
    const auto model = shipped_model();
    KeepOut k;
    ArmState from = neutral_state(), to = neutral_state();
    from.q[0] = deg(-60);
    to.q[0] = deg(60);
    k.zones = {{"sheet", {0.15, -0.0005, 0.0}, {0.6, 0.0005, 0.5}}};
    auto plan = plan_joint_move(model, from, to);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    const auto crossed = check_plan(model.arm, k, pulses_of(from), *plan);
    ASSERT_FALSE(crossed.ok());
    EXPECT_EQ(crossed.error().code, "keep_out");
    EXPECT_EQ(context(crossed.error(), "zone"), "sheet");
    EXPECT_NE(crossed.error().message.find("group 1 of"), std::string::npos) << crossed.error().message;
    to.q[0] = deg(-20);
    auto short_of_it = plan_joint_move(model, from, to);
    ASSERT_TRUE(short_of_it.ok());
    const auto short_checked = check_plan(model.arm, k, pulses_of(from), *short_of_it);
    EXPECT_TRUE(short_checked.ok()) << short_checked.error().message;
}

// The channels' pulses at time t of an execution: each step's channels ramp linearly from where
// they stood when it was issued to its targets, over the group's real interval.
ChannelPulses pulses_at(const MotionPlan& plan, const testing::Execution& run, const ChannelPulses& start, double t) {
    ChannelPulses now = start;
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
        const double from = run.start_s[k], to = run.step_finish_s[k];
        for (const auto& target : plan.steps[k].targets) {
            auto& pulse = now[static_cast<std::size_t>(target.channel)];
            if (t <= from) continue;
            const double f = t >= to ? 1.0 : (t - from) / (to - from);
            pulse = static_cast<int>(std::lround(pulse + (target.pulse_us - pulse) * f));
        }
    }
    return now;
}

// The rule itself: random joint moves past random zones. Whatever form the guard lets through,
// run with the link's latency anywhere between none and 0.3 s per step, keeps the body at least
// half the margin from every zone at every millisecond.
TEST(KeepOutPlan, WhatTheGuardLetsThroughStaysClearHoweverTheLinkTimesIt) {
    const auto model = shipped_model();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int passed = 0, refused = 0, regrouped = 0;
    for (int trial = 0; trial < 80; ++trial) {
        KeepOut k;
        k.table = false;
        ArmState from = neutral_state(), to = neutral_state();
        for (int j = 0; j < 4; ++j) {
            const auto& limits = model.arm.joints[static_cast<std::size_t>(j)].limits;
            const double span = (limits.max_rad - limits.min_rad) * 0.6;
            const double middle = (limits.max_rad + limits.min_rad) / 2;
            from.q[j] = middle + span * (u(rng) - 0.5);
            to.q[j] = middle + span * (u(rng) - 0.5);
        }
        const Eigen::Vector3d centre(0.1 + 0.25 * u(rng), 0.5 * (u(rng) - 0.5), 0.05 + 0.3 * u(rng));
        k.zones = {zone_around("z", centre, Eigen::Vector3d(0.02 * u(rng) + 0.0005, 0.02 * u(rng) + 0.0005, 0.03))};
        if (!validate_keep_out(model.arm.geometry, k).ok() || !check_pose(model.arm.geometry, k, from.q).ok()) continue;
        auto plan = plan_joint_move(model, from, to);
        if (!plan.ok()) continue;
        const ChannelPulses start = pulses_of(from);
        auto guarded = guard_plan(model.arm, k, start, *plan);
        if (!guarded.ok()) {
            EXPECT_EQ(guarded.error().code, "keep_out") << guarded.error().message;
            ++refused;
            continue;
        }
        ++passed;
        if (guarded->steps.size() != plan->steps.size()) ++regrouped;
        for (int run = 0; run < 4; ++run) {
            const auto executed = testing::execute(model, *guarded, start, [&] { return run == 0 ? 0.0 : 0.3 * u(rng); });
            EXPECT_LE(executed.peak_ma, model.budget_ma);
            for (double t = 0.0; t <= executed.finish_s; t += 0.001) {
                const auto q = commanded_angles(model.arm, pulses_at(*guarded, executed, start, t));
                ASSERT_GE(body_clearance(k, q), k.margin_m / 2 - 0.0005) << "trial " << trial << ", run " << run << " at " << t << " s";
            }
        }
    }
    EXPECT_GT(passed, 15);
    EXPECT_GT(refused, 3);
    EXPECT_GT(regrouped, 2) << "the waves were never needed";
}

TEST(KeepOutPlan, WavesAreLagFreeWithinTheBudgetAndEndWhereThePlanEnds) {
    const auto model = shipped_model();
    ArmState from = neutral_state(), to = neutral_state();
    from.q << deg(-40), deg(70), deg(-60), deg(-30), deg(0);
    to.q << deg(50), deg(110), deg(-120), deg(20), deg(45);
    to.gripper_width_m = 0.01;
    auto plan = plan_joint_move(model, from, to);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    ASSERT_FALSE(lag_free(*plan)) << "the power-aware schedule overlaps its servos";
    const ChannelPulses start = pulses_of(from);
    const MotionPlan waves = in_waves(*plan, start);
    EXPECT_TRUE(lag_free(waves));
    EXPECT_LT(waves.steps.size(), plan->steps.size());
    EXPECT_GE(waves.duration_s(), plan->duration_s());
    for (const auto& wave : waves.steps) {
        EXPECT_LE(wave.targets.size(), 4u);
        EXPECT_LE(testing::wire_line(wave).size(), device::kMaxCommandBytes);
    }
    const auto late = testing::execute(model, waves, start, [] { return 0.05; });
    EXPECT_LE(late.peak_ma, model.budget_ma);
    EXPECT_FALSE(late.replaced_a_ramp);
    EXPECT_EQ(late.end_pulses, testing::execute(model, *plan, start).end_pulses);
}

TEST(KeepOutJog, AJoggedJointStopsShortOfAZoneAndNotShortOfOpenSpace) {
    KeepOut k;
    const arm::JointVector q = neutral_state().q;
    const auto& base = shipped_arm().joints[0].limits;
    EXPECT_DOUBLE_EQ(*clear_until(geometry(), k, q, 0, base.max_rad), base.max_rad);
    // A post on the left of the arm, in the swing of its forearm.
    const Eigen::Vector3d forearm_tip = body_capsules(geometry(), k.body, q)[2].b;
    const double r = forearm_tip.head<2>().norm();
    const Eigen::Vector3d at_45(r * std::cos(deg(45)), r * std::sin(deg(45)), forearm_tip.z());
    k.zones = {zone_around("post", at_45, {0.01, 0.01, 0.2})};
    const auto stop = clear_until(geometry(), k, q, 0, base.max_rad);
    ASSERT_TRUE(stop.ok());
    EXPECT_LT(*stop, deg(45));
    EXPECT_GT(*stop, deg(20));
    arm::JointVector there = q;
    there[0] = *stop;
    EXPECT_TRUE(check_pose(geometry(), k, there).ok());
    there[0] = *stop + k.margin_m / lever_arms(geometry(), k.body)[0];
    EXPECT_FALSE(check_pose(geometry(), k, there).ok()) << "it stops at the last clear sample, not earlier";
    // Turning away from the post is not limited by it.
    EXPECT_DOUBLE_EQ(*clear_until(geometry(), k, q, 0, base.min_rad), base.min_rad);
    // Already against it, the first step in is refused.
    there[0] = *stop;
    EXPECT_EQ(clear_until(geometry(), k, there, 0, base.max_rad).error().code, "keep_out");
}

}  // namespace
}  // namespace armd::motion
