#pragma once
// The config file's sections for `armd serve`, loaded and checked before anything starts, and
// the table layout the page draws.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "arm/arm_config.hpp"
#include "calibration/calibration_section.hpp"
#include "calibration/sensor_calibration_section.hpp"
#include "common/result.hpp"
#include "motion/motion_model.hpp"
#include "sensor/sensor_config.hpp"
#include "sim/scenario.hpp"
#include "sorting/sorting_config.hpp"

namespace armd::app {

struct AppConfig {
    arm::ArmConfig arm;  // as calibrated: the nominal one with the measured servos laid over it
    arm::ArmConfig nominal_arm;  // the arm section as written: the simulator builds its world from it
    calibration::ServoCalibrationSection servo_calibration;
    sensor::SensorModel sensor;          // as calibrated: the sensor section's curve as this unit's sweep fitted it
    sensor::SensorModel nominal_sensor;  // the sensor section as written: the simulator's world and the fit start from it
    calibration::SensorCalibrationSection sensor_calibration;
    sorting::SortingConfig sorting;
    motion::MotionModel motion;
};

// Every section validated; the error names the file and the field.
Result<AppConfig> load_app_config(const std::filesystem::path& file);

// The scenario's table in millimetres (sorting area, bins, placement areas).
nlohmann::json layout_from_scenario(const sim::Scenario& scenario);
// Without a scenario: the taught poses' grip points stand for where things are.
nlohmann::json layout_from_poses(const AppConfig& config);

}  // namespace armd::app
