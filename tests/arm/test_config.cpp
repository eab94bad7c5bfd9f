#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "arm/config_loader.hpp"
#include "test_support.hpp"

namespace armd::arm {
namespace {

using nlohmann::json;
using testing::shipped_config;

json shipped_json() {
    std::ifstream in(ARMD_CONFIG_FILE);
    std::stringstream text;
    text << in.rdbuf();
    return json::parse(text.str());
}

// The message a single edit of the shipped config is refused with, or "" if it loads.
std::string refusal(const std::function<void(json&)>& edit) {
    json doc = shipped_json();
    edit(doc);
    const auto parsed = parse_arm_config(doc.dump());
    if (parsed.ok()) return "";
    EXPECT_EQ(parsed.error().code, "invalid_config");
    return parsed.error().message;
}

TEST(ArmConfig, ShippedConfigIsThePapersArm) {
    const ArmConfig& arm = shipped_config();
    EXPECT_NEAR(arm.geometry.base_height_m, 0.06731, 1e-12);
    EXPECT_NEAR(arm.geometry.upper_arm_m, 0.14605, 1e-12);
    EXPECT_NEAR(arm.geometry.forearm_m, 0.187325, 1e-12);
    EXPECT_NEAR(arm.geometry.tool_m, 0.0845, 1e-12);
    const int channels[] = {0, 1, 2, 3, 5};
    const int pins[] = {2, 3, 4, 10, 12};
    const double torque_kgcm[] = {6.0, 24.7, 13.2, 9.6, 4.8};
    for (int i = 0; i < kJointCount; ++i) {
        EXPECT_EQ(arm.joints[i].name, kJointNames[i]);
        EXPECT_EQ(arm.joints[i].channel, channels[i]);
        EXPECT_EQ(arm.joints[i].pin, pins[i]);
        EXPECT_NEAR(arm.joints[i].servo.rated_torque_nm, torque_kgcm[i] * 0.0980665, 1e-12);
    }
    EXPECT_EQ(arm.gripper.channel, 4);
    EXPECT_EQ(arm.gripper.pin, 11);
    EXPECT_EQ(arm.gripper.servo.model, "HS-422");
    EXPECT_NEAR(arm.supply.budget_a, 2.25, 1e-12);
    EXPECT_NEAR(arm.sensor_mount.direction.norm(), 1.0, 1e-12);
}

TEST(ArmConfig, OtherTopLevelSectionsAreIgnored) {
    EXPECT_EQ(refusal([](json& d) {
                  d["sensor"] = {{"anything", 1}};
                  d["poses"] = json::array();
              }),
              "");
}

TEST(ArmConfig, RefusalsNameTheField) {
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][2]["calibration"]["us_per_deg"] = 0; }),
              "arm.joints[2].calibration.us_per_deg must be > 0");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["geometry"].erase("forearm_mm"); }),
              "arm.geometry.forearm_mm is missing");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["geometry"]["upper_arm_mm"] = "long"; }),
              "arm.geometry.upper_arm_mm must be a number");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][1]["calibration"]["us_per_degree"] = 10; }),
              "arm.joints[1].calibration.us_per_degree is not a known field");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][3]["channel"] = 1; }),
              "arm.joints[3].channel is used twice");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][4]["channel"] = 4; }),
              "arm.joints[4].channel is used twice");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][0]["channel"] = 6; }),
              "arm.joints[0].channel must be in 0..5");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][0]["calibration"]["direction"] = 0; }),
              "arm.joints[0].calibration.direction must be 1 or -1");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][2]["limits"]["max_deg"] = 30; }),
              "arm.joints[2].limits.max_deg maps outside calibration.min_us..max_us");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][0]["limits"]["min_deg"] = 95; }),
              "arm.joints[0].limits.min_deg must be < max_deg");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][1]["calibration"]["max_us"] = 2600; }),
              "arm.joints[1].calibration.max_us must be <= 2500 (the firmware's range)");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][1]["name"] = "elbow"; }),
              "arm.joints[1].name must be \"shoulder\" (joints are listed base to wrist_rotate)");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][1]["masses"][0]["mass_g"] = -3; }),
              "arm.joints[1].masses[0].mass_g must be > 0");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][1]["masses"][1]["distance_mm"] = 200; }),
              "arm.joints[1].masses[1].distance_mm must not exceed the link's length");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"][3]["servo"]["speed_s_per_60deg"] = 0; }),
              "arm.joints[3].servo.speed_s_per_60deg must be > 0");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["gripper"]["open_us"] = 3000; }),
              "arm.gripper.open_us must lie in min_us..max_us");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["gripper"]["closed_width_mm"] = 40; }),
              "arm.gripper.closed_width_mm must be < open_width_mm");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["supply"]["budget_ma"] = 0; }),
              "arm.supply.budget_ma must be > 0");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["sensor_mount"]["direction"] = {0, 0, 0}; }),
              "arm.sensor_mount.direction must not be the zero vector");
    EXPECT_EQ(refusal([](json& d) { d["arm"]["joints"].erase(4); }),
              "arm.joints must be an array of 5 joints");
    EXPECT_EQ(refusal([](json& d) { d.erase("arm"); }), "arm is missing");
}

TEST(ArmConfig, SyntaxAndFileErrorsHaveTheirOwnCodes) {
    EXPECT_EQ(parse_arm_config("{\"arm\": ").error().code, "config_syntax");
    const auto missing = load_arm_config("/nonexistent/al5d.json");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, "config_unreadable");
}

}  // namespace
}  // namespace armd::arm
