#include "sensor/sensor_config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

using armd::sensor::sensor_model_from_config;

TEST(SensorConfig, MissingSectionGivesTheDatasheetCurve) {
    const auto model = sensor_model_from_config(nlohmann::json::object());
    ASSERT_TRUE(model.ok());
    EXPECT_NEAR(model->curve.volts_at(0.10), 2.3, 1e-9);
    EXPECT_EQ(model->adc.bits, 10);
}

TEST(SensorConfig, ReadsATableInMillimetres) {
    const auto config = nlohmann::json::parse(R"({"sensor": {
        "curve": [[10, 0.5], [60, 3.0], [100, 2.0], [800, 0.4]], "ambiguous_below_mm": 120}})");
    const auto model = sensor_model_from_config(config);
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_NEAR(model->curve.volts_at(0.10), 2.0, 1e-9);
    EXPECT_DOUBLE_EQ(model->curve.ambiguous_below_m(), 0.12);
}

TEST(SensorConfig, NamesTheRefusedField) {
    const auto config = nlohmann::json::parse(R"({"sensor": {"curve": [[10, 0.5], "x"]}})");
    const auto model = sensor_model_from_config(config);
    ASSERT_FALSE(model.ok());
    EXPECT_NE(model.error().message.find("sensor.curve[1]"), std::string::npos);
}

TEST(SensorConfig, RoundTripsRawToDistance) {
    const auto model = sensor_model_from_config(nlohmann::json::object());
    ASSERT_TRUE(model.ok());
    const auto raw = model->adc.to_raw(model->curve.volts_at(0.138));
    EXPECT_NEAR(model->distance_from_raw(raw).distance_m, 0.138, 0.002);
}
