// The config's sensor_calibration section: read, laid over the typical curve, written back.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

#include "calibration/sensor_calibration_section.hpp"
#include "common/config_file.hpp"

namespace armd::calibration {
namespace {

using nlohmann::json;

SensorCalibrationSection one_sweep() {
    SensorCalibrationSection s;
    s.gain = 0.94;
    s.offset_v = 0.11;
    SweepRecord r{.version = 1, .at = parse_iso("2026-12-17T21:02:11.000Z").value(), .fit = {}, .arm_time_s = 21.5};
    r.fit.gain = 0.94;
    r.fit.offset_v = 0.11;
    r.fit.fold_m = 0.060;
    r.fit.rms_error_m = 0.0004;
    r.fit.max_error_m = 0.0011;
    r.fit.points = {{{0.055, 2.95}, false, 0.01, std::nullopt}, {{0.138, 1.73}, true, -0.002, 0.0003}};
    r.fit.fitted_count = 1;
    s.history.push_back(r);
    return s;
}

TEST(SensorCalibrationSection, AbsentMeansTheTypicalCurve) {
    const auto section = parse_sensor_calibration(json::object());
    ASSERT_TRUE(section);
    EXPECT_FALSE(section->gain);
    const auto model = calibrated_sensor(sensor::SensorModel{}, *section);
    ASSERT_TRUE(model);
    EXPECT_EQ(model->curve.volts_at(0.138), sensor::IrCurve::gp2y0a21().volts_at(0.138));
}

TEST(SensorCalibrationSection, WhatIsWrittenIsReadBackAndLaidOverTheCurve) {
    const json document = {{"sensor_calibration", json(sensor_calibration_json(one_sweep()))}};
    const auto section = parse_sensor_calibration(document);
    ASSERT_TRUE(section) << section.error().message;
    EXPECT_EQ(*section->gain, 0.94);
    ASSERT_EQ(section->history.size(), 1u);
    EXPECT_EQ(sweep_record_json(section->history[0]), sweep_record_json(one_sweep().history[0]));
    const auto model = calibrated_sensor(sensor::SensorModel{}, *section);
    ASSERT_TRUE(model);
    EXPECT_NEAR(model->curve.volts_at(0.138), 0.94 * sensor::IrCurve::gp2y0a21().volts_at(0.138) + 0.11, 1e-9);
}

TEST(SensorCalibrationSection, BadSectionsNameTheirField) {
    auto document = json{{"sensor_calibration", json(sensor_calibration_json(one_sweep()))}};
    document["sensor_calibration"]["history"][0]["at"] = "yesterday";
    auto refused = parse_sensor_calibration(document);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, "invalid_config");
    EXPECT_NE(refused.error().message.find("sensor_calibration.history[0].at"), std::string::npos) << refused.error().message;
    document = json{{"sensor_calibration", {{"gain", "high"}, {"offset_v", 0}}}};
    refused = parse_sensor_calibration(document);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("sensor_calibration.gain"), std::string::npos) << refused.error().message;
    // A gain that takes the curve to 0 V somewhere cannot be laid over it.
    const auto section = parse_sensor_calibration(json{{"sensor_calibration", {{"gain", 0.5}, {"offset_v", -0.3}}}});
    ASSERT_TRUE(section);
    EXPECT_FALSE(calibrated_sensor(sensor::SensorModel{}, *section));
}

TEST(SensorCalibrationSection, GaugeChecksAreKeptWithTheirError) {
    SensorCalibrationSection s = one_sweep();
    s.checks.push_back({.at = parse_iso("2026-12-17T22:00:00.000Z").value(), .sweep_version = 1, .height_m = 0.040,
                        .measured_m = 0.0404, .distance_m = 0.0976, .raised = false});
    const json written = sensor_calibration_json(s);
    EXPECT_DOUBLE_EQ(written["checks"][0]["error_mm"].get<double>(), 0.4);
    const auto read = parse_sensor_calibration(json{{"sensor_calibration", written}});
    ASSERT_TRUE(read) << read.error().message;
    ASSERT_EQ(read->checks.size(), 1u);
    EXPECT_NEAR(read->checks[0].error_m(), 0.0004, 1e-9);
    EXPECT_EQ(read->checks[0].sweep_version, 1);
    json bad = written;
    bad["checks"][0].erase("measured_mm");
    const auto refused = parse_sensor_calibration(json{{"sensor_calibration", bad}});
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("checks[0].measured_mm"), std::string::npos) << refused.error().message;
}

TEST(SensorCalibrationSection, SavingReplacesTheSectionAndLeavesEveryOtherByte) {
    const auto file = std::filesystem::temp_directory_path() / ("armd-sensor-section-" + std::to_string(::getpid()) + ".json");
    const std::string before = "{\n  \"arm\": {\"name\": \"x\"},\n  \"sensor\": {\"model\": \"GP2Y0A21YK0F\"}\n}\n";
    std::ofstream(file) << before;
    ASSERT_TRUE(save_sensor_calibration(file, one_sweep()).ok());
    const std::string after = read_text(file).value();
    // Everything up to the end of the last section as it was; the new one follows it.
    const std::string sections = before.substr(0, before.rfind('}', before.rfind('}') - 1) + 1);
    EXPECT_EQ(after.substr(0, sections.size()), sections);
    const auto section = parse_sensor_calibration(json::parse(after));
    ASSERT_TRUE(section);
    EXPECT_EQ(section->latest_version(), 1);
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace armd::calibration
