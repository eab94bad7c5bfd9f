// The config's servo_calibration section: read, laid over the nominal arm, written back.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "arm/config_loader.hpp"
#include "calibration/calibration_section.hpp"
#include "common/config_file.hpp"
#include "common/units.hpp"

namespace armd::calibration {
namespace {

using nlohmann::json;

arm::ArmConfig shipped() { return arm::load_arm_config(ARMD_CONFIG_DIR "/al5d.json").value(); }

ServoCalibrationSection one_shoulder() {
    ServoCalibrationSection s;
    s.servos["shoulder"] = {1531.5, 10.3 / kDeg, -1};
    s.history.push_back({.version = 1,
                         .at = parse_iso("2026-12-17T19:02:11.000Z").value(),
                         .joint = "shoulder",
                         .references = {ReferencePoint{90 * kDeg, 1531}, ReferencePoint{135 * kDeg, 1067}},
                         .before = {1500, 10 / kDeg, -1},
                         .after = {1531.5, 10.3 / kDeg, -1}});
    return s;
}

TEST(CalibrationSection, AbsentIsEmptyAndTheArmStaysNominal) {
    const auto section = parse_servo_calibration(json{{"arm", json::object()}}, shipped());
    ASSERT_TRUE(section.ok());
    EXPECT_TRUE(section->servos.empty());
    EXPECT_EQ(section->latest_version(), 0);
    EXPECT_EQ(calibrated_arm(shipped(), *section).joints[1].calibration.neutral_us, 1500);
}

TEST(CalibrationSection, WhatIsWrittenIsReadBackAndLaidOverOnlyItsJoint) {
    const json document = {{"servo_calibration", json(servo_calibration_json(one_shoulder()))}};
    const auto section = parse_servo_calibration(document, shipped());
    ASSERT_TRUE(section.ok()) << section.error().message;
    ASSERT_EQ(section->history.size(), 1u);
    EXPECT_EQ(iso_text(section->history[0].at), "2026-12-17T19:02:11.000Z");
    EXPECT_DOUBLE_EQ(section->history[0].references[1].pulse_us, 1067);
    const auto arm = calibrated_arm(shipped(), *section);
    EXPECT_DOUBLE_EQ(arm.joints[1].calibration.neutral_us, 1531.5);
    EXPECT_NEAR(arm.joints[1].calibration.us_per_rad * kDeg, 10.3, 1e-12);
    EXPECT_EQ(arm.joints[1].calibration.min_us, 600) << "the pulse range stays the arm section's";
    EXPECT_EQ(arm.joints[0].calibration.neutral_us, 1500);
}

TEST(CalibrationSection, BadSectionsNameTheirField) {
    const auto refused = [](json section) {
        const auto parsed = parse_servo_calibration(json{{"servo_calibration", section}}, shipped());
        EXPECT_FALSE(parsed.ok());
        return parsed.ok() ? std::string() : parsed.error().message;
    };
    EXPECT_NE(refused({{"servos", {{"knee", {{"neutral_us", 1500}, {"us_per_deg", 10}, {"direction", 1}}}}}}).find("servos.knee"),
              std::string::npos);
    EXPECT_NE(refused({{"servos", {{"base", {{"neutral_us", 2450}, {"us_per_deg", 10}, {"direction", 1}}}}}})
                  .find("servos.base.neutral_us"),
              std::string::npos);
    EXPECT_NE(refused({{"servos", {{"base", {{"neutral_us", 1500}, {"us_per_deg", 10}, {"direction", 0}}}}}})
                  .find("direction"),
              std::string::npos);
    EXPECT_NE(refused({{"sevros", json::object()}}).find("sevros"), std::string::npos);
    json twice = servo_calibration_json(one_shoulder());
    twice["history"].push_back(twice["history"][0]);
    EXPECT_NE(refused(twice).find("history[1].version"), std::string::npos);
}

// The elbow (nominal -165..0 deg, 1500 us at -90, 10 us/deg) stopped at -148 and backed off to
// -145: 2050 us after its fit below; its top left as the config has it.
ServoCalibrationSection elbow_stopped() {
    ServoCalibrationSection s = one_shoulder();
    s.servos["elbow"] = {1520, 10 / kDeg, 1};
    s.ranges["elbow"] = {970, 2400};
    s.end_history.push_back({.version = 2,
                             .at = parse_iso("2026-12-17T19:10:00.000Z").value(),
                             .joint = "elbow",
                             .end = End::min,
                             .stop_us = 940,
                             .before = {750, 2400},
                             .after = {970, 2400}});
    return s;
}

TEST(CalibrationSection, AJointsRangeNarrowsItsPulsesAndItsLimitsThroughItsFit) {
    const json document = {{"servo_calibration", json(servo_calibration_json(elbow_stopped()))}};
    const auto section = parse_servo_calibration(document, shipped());
    ASSERT_TRUE(section.ok()) << section.error().message;
    EXPECT_EQ(section->latest_version(), 2);
    ASSERT_EQ(section->end_history.size(), 1u);
    EXPECT_EQ(section->end_history[0].end, End::min);
    EXPECT_DOUBLE_EQ(section->end_history[0].stop_us, 940);
    const auto arm = calibrated_arm(shipped(), *section);
    const auto& elbow = arm.joints[2];
    EXPECT_DOUBLE_EQ(elbow.calibration.min_us, 970);
    EXPECT_DOUBLE_EQ(elbow.calibration.max_us, 2400);
    // 970 us through the fit: -90 + (970 - 1520) / 10 = -145 deg; 2400 us would be -2, inside 0.
    EXPECT_NEAR(elbow.limits.min_rad / kDeg, -145, 1e-9);
    EXPECT_NEAR(elbow.limits.max_rad / kDeg, -2, 1e-9);
    EXPECT_DOUBLE_EQ(arm.joints[1].limits.min_rad, shipped().joints[1].limits.min_rad) << "only the elbow's";
}

TEST(CalibrationSection, ARangeOutsideTheConfigsOrUpsideDownIsRefused) {
    const auto refused = [](json ranges) {
        json section = servo_calibration_json(ServoCalibrationSection{});
        section["ranges"] = std::move(ranges);
        const auto parsed = parse_servo_calibration(json{{"servo_calibration", section}}, shipped());
        return parsed.ok() ? std::string() : parsed.error().message;
    };
    EXPECT_NE(refused({{"elbow", {{"min_us", 550}, {"max_us", 2400}}}}).find("ranges.elbow.min_us"), std::string::npos);
    EXPECT_NE(refused({{"elbow", {{"min_us", 2000}, {"max_us", 1000}}}}).find("ranges.elbow.min_us"), std::string::npos);
    EXPECT_NE(refused({{"knee", {{"min_us", 900}, {"max_us", 2000}}}}).find("ranges.knee"), std::string::npos);
    json bad_end = servo_calibration_json(elbow_stopped());
    bad_end["end_history"][0]["end"] = "top";
    const auto parsed = parse_servo_calibration(json{{"servo_calibration", bad_end}}, shipped());
    ASSERT_FALSE(parsed.ok());
    EXPECT_NE(parsed.error().message.find("end_history[0].end"), std::string::npos);
}

TEST(CalibrationSection, SavingReplacesTheSectionAndLeavesEveryOtherByte) {
    const auto file = std::filesystem::temp_directory_path() / ("armd-cal-" + std::to_string(::getpid()) + ".json");
    const std::string original = read_text(ARMD_CONFIG_DIR "/al5d.json").value();
    std::ofstream(file) << original;
    ASSERT_TRUE(save_servo_calibration(file, one_shoulder()).ok());
    const std::string saved = read_text(file).value();
    // Everything up to the end of the last section as it was; the new one follows it.
    const std::string sections = original.substr(0, original.rfind('}', original.rfind('}') - 1) + 1);
    EXPECT_EQ(saved.substr(0, sections.size()), sections);
    EXPECT_NE(saved.find("\"servo_calibration\": {", sections.size()), std::string::npos);
    const auto section = parse_servo_calibration(json::parse(saved), shipped());
    ASSERT_TRUE(section.ok()) << section.error().message;
    EXPECT_EQ(section->latest_version(), 1);
    EXPECT_TRUE(arm::load_arm_config(file).ok()) << "the arm section still loads";
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace armd::calibration
