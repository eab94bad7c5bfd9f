// A varied unit: drawn from a seed within the datasheet's spread, read from a file with its
// errors named, and the simulated arm built to it while armd's config stays nominal.
#include "sim/unit.hpp"

#include <algorithm>
#include <cmath>

#include "common/units.hpp"
#include "sim_fixture.hpp"

namespace armd::sim {
namespace {

using namespace testing;

double span_v(const sensor::IrCurve& curve) { return curve.volts_at(0.10) - curve.volts_at(0.80); }

TEST(Unit, ASeedGivesTheSameUnitWithinTheDatasheetsSpread) {
    const auto nominal = shipped_sensor();
    EXPECT_EQ(unit_json(unit_from_seed(7, nominal.curve)), unit_json(unit_from_seed(7, nominal.curve)));
    EXPECT_NE(unit_json(unit_from_seed(7, nominal.curve)), unit_json(unit_from_seed(8, nominal.curve)));
    double widest_offset = 0, widest_scale = 0;
    for (unsigned seed = 1; seed <= 200; ++seed) {
        const Unit unit = unit_from_seed(seed, nominal.curve);
        for (const auto& joint : unit.joints) {
            EXPECT_LE(std::abs(joint.offset_rad), 7.5 * kDeg);
            EXPECT_LE(std::abs(joint.scale - 1), 0.05);
            EXPECT_FALSE(joint.reversed);
            widest_offset = std::max(widest_offset, std::abs(joint.offset_rad));
            widest_scale = std::max(widest_scale, std::abs(joint.scale - 1));
        }
        const auto sensor = true_sensor(nominal, unit);
        ASSERT_TRUE(sensor.ok()) << sensor.error().message;
        const double far = sensor->curve.volts_at(0.80);
        EXPECT_GE(far, 0.25 - 1e-9);
        EXPECT_LE(far, 0.55 + 1e-9);
        EXPECT_GE(span_v(sensor->curve), 1.65 - 1e-9);
        EXPECT_LE(span_v(sensor->curve), 2.15 + 1e-9);
    }
    // The draws use their ranges, not a corner of them.
    EXPECT_GT(widest_offset, 7 * kDeg);
    EXPECT_GT(widest_scale, 0.045);
}

TEST(Unit, AFileNamesTheFieldItRefuses) {
    const auto refused = [](const char* text) { return parse_unit(nlohmann::json::parse(text)).error().message; };
    EXPECT_NE(refused(R"({"joints": [{}, {}]})").find("unit.joints"), std::string::npos);
    EXPECT_NE(refused(R"({"joints": [{}, {"scale": 2}, {}, {}, {}]})").find("unit.joints[1].scale"), std::string::npos);
    EXPECT_NE(refused(R"({"joints": [{}, {}, {"offset_deg": "3"}, {}, {}]})").find("unit.joints[2].offset_deg"),
              std::string::npos);
    EXPECT_NE(refused(R"({"sensor": {"gain": 0}})").find("unit.sensor.gain"), std::string::npos);
    EXPECT_NE(refused(R"({"joints": [{}, {}, {"stops_deg": [10, -10]}, {}, {}]})").find("unit.joints[2].stops_deg"),
              std::string::npos);
    EXPECT_NE(refused(R"({"joints": [{}, {}, {"stops_deg": [10]}, {}, {}]})").find("unit.joints[2].stops_deg"),
              std::string::npos);
    const auto stopped = parse_unit(nlohmann::json::parse(R"({"joints": [{}, {}, {"stops_deg": [-150, -5]}, {}, {}]})"));
    ASSERT_TRUE(stopped.ok()) << stopped.error().message;
    ASSERT_TRUE(stopped->joints[2].stops_rad.has_value());
    EXPECT_NEAR((*stopped->joints[2].stops_rad)[0], -150 * kDeg, 1e-12);
    EXPECT_EQ(unit_json(*stopped)["joints"][2]["stops_deg"], nlohmann::json({-150.0, -5.0}));
    EXPECT_FALSE(unit_json(*stopped)["joints"][1].contains("stops_deg"));
    const auto unit = parse_unit(nlohmann::json::parse(
        R"({"joints": [{}, {"offset_deg": 3, "scale": 1.02}, {}, {}, {"reversed": true}], "sensor": {"offset_v": -0.1}})"));
    ASSERT_TRUE(unit.ok()) << unit.error().message;
    EXPECT_NEAR(unit->joints[1].offset_rad, 3 * kDeg, 1e-12);
    EXPECT_TRUE(unit->joints[4].reversed);
    // A variation that takes the curve to 0 V is refused against the curve it varies.
    const auto sunk = parse_unit(nlohmann::json::parse(R"({"sensor": {"gain": 0.5, "offset_v": -0.45}})"));
    ASSERT_TRUE(sunk.ok());
    const auto sensor = true_sensor(shipped_sensor(), *sunk);
    ASSERT_FALSE(sensor.ok());
    EXPECT_EQ(sensor.error().code, "invalid_unit");
}

// The pulses armd would send for a pose, on a unit whose shoulder is 3° off and 2 % slow and
// whose wrist rotate is reversed: the protractor (truth) reads what the unit makes of them.
TEST(Unit, TheWorldIsBuiltToTheUnitNotToTheConfig) {
    const auto nominal = shipped_arm();
    Unit unit = *parse_unit(nlohmann::json::parse(
        R"({"joints": [{}, {"offset_deg": 3, "scale": 1.02}, {}, {}, {"reversed": true}]})"));
    World world(true_arm(nominal, unit), shipped_sensor(), scenario("empty-area"));
    const std::array<double, arm::kJointCount> wanted_deg{10, 70, -60, -20, 30};
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& joint = nominal.joints[static_cast<std::size_t>(i)];
        world.command_pulse(joint.channel, arm::pulse_for_angle(joint.calibration, wanted_deg[i] * kDeg).value());
    }
    for (int i = 0; i < 400; ++i) world.step(0.01);
    const auto truth = world.truth()["joints_deg"];
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& cal = nominal.joints[static_cast<std::size_t>(i)].calibration;
        const double neutral_deg = cal.neutral_rad / kDeg;
        const auto& v = unit.joints[static_cast<std::size_t>(i)];
        const double turned = (wanted_deg[i] - neutral_deg) / v.scale * (v.reversed ? -1 : 1);
        EXPECT_NEAR(truth[i].get<double>(), neutral_deg + v.offset_rad / kDeg + turned, 0.05) << "joint " << i;
    }
    EXPECT_GT(std::abs(truth[1].get<double>() - 70), 2.0) << "the shoulder is not where armd thinks";
}

// Over the empty table the unit's sensor gives its own curve's voltage, not the nominal one.
TEST(Unit, TheSensorReadsItsOwnCurve) {
    const auto nominal = shipped_sensor();
    const Unit unit = unit_from_seed(11, nominal.curve);
    World world(shipped_arm(), true_sensor(nominal, unit).value(), scenario("empty-area"));
    pose_world(world, measuring_pose(), world.arm().gripper.calibration.open_us);
    double sum = 0;
    const int n = 200;
    double distance = 0;
    for (int i = 0; i < n; ++i) {
        const auto out = world.sample_ir();
        sum += out.volts;
        distance = out.distance_m;
    }
    const double expected = unit.sensor.gain * nominal.curve.volts_at(distance) + unit.sensor.offset_v;
    EXPECT_NEAR(sum / n, expected, 0.003);
    EXPECT_GT(std::abs(expected - nominal.curve.volts_at(distance)), 0.01) << "seed 11 varies the curve";
}

}  // namespace
}  // namespace armd::sim
