#pragma once
// The config file's "sensor_calibration" section: this unit's IR sensor as its sweep measured it,
// laid over the sensor section's curve (which stays the datasheet's typical one), every sweep
// saved with its points, fit and residuals, oldest first, and every gauge block checked since.
//
//   "sensor_calibration": {
//     "gain": 0.962, "offset_v": 0.118,
//     "history": [{"version": 1, "at": "2026-12-17T21:02:11.000Z", "gain": 0.962, "offset_v": 0.118,
//                  "fold_mm": 60, "rms_error_mm": 0.3, "max_error_mm": 0.8, "arm_time_s": 21.4,
//                  "points": [{"distance_mm": 53.1, "volts": 2.91, "fitted": false,
//                              "residual_v": 0.01, "error_mm": null}, ...]}],
//     "checks": [{"at": "...", "sweep_version": 1, "height_mm": 40, "measured_mm": 40.4,
//                 "error_mm": 0.4, "distance_mm": 97.8, "raised": false}]
//   }
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <vector>

#include "common/result.hpp"
#include "common/time_text.hpp"
#include "sensor/curve_fit.hpp"
#include "sensor/sensor_config.hpp"

namespace armd::calibration {

struct SweepRecord {
    int version = 0;
    UtcTime at;
    sensor::SensorFit fit;
    double arm_time_s = 0.0;
};

// A gauge block of known height measured from the measure pose as a sort measures.
struct GaugeCheck {
    UtcTime at;
    int sweep_version = 0;  // the sweep in effect; 0: the typical curve
    double height_m = 0.0;  // as the operator gave it
    double measured_m = 0.0;
    double distance_m = 0.0;
    bool raised = false;    // re-measured from higher up: the first reading may lay on the near branch

    double error_m() const { return measured_m - height_m; }
};

struct SensorCalibrationSection {
    std::optional<double> gain;  // none: never swept, the typical curve in effect
    double offset_v = 0.0;
    std::vector<SweepRecord> history;
    std::vector<GaugeCheck> checks;

    int latest_version() const { return history.empty() ? 0 : history.back().version; }
};

// From the config document; absent: empty. Error code "invalid_config", naming the field.
Result<SensorCalibrationSection> parse_sensor_calibration(const nlohmann::json& document);
// The sensor section's model with this unit's curve, when it has been swept.
Result<sensor::SensorModel> calibrated_sensor(sensor::SensorModel nominal, const SensorCalibrationSection& section);
nlohmann::ordered_json sensor_calibration_json(const SensorCalibrationSection& section);
nlohmann::ordered_json sweep_record_json(const SweepRecord& record);
nlohmann::ordered_json gauge_check_json(const GaugeCheck& check);

// The section replaced in `file`, atomically, every other byte as it was. Error codes:
// "config_unreadable", "config_syntax", "config_unwritable".
Status save_sensor_calibration(const std::filesystem::path& file, const SensorCalibrationSection& section);

}  // namespace armd::calibration
