#pragma once
// The config file's "servo_calibration" section: this unit's servos as measured, laid over the
// arm section's nominal calibration (which stays as the arm was designed), and every
// calibration saved, with its date, references and result, oldest first. Only the neutral pulse,
// the scale and the direction are measured; the pulse range and the neutral angle stay the arm
// section's.
//
//   "servo_calibration": {
//     "servos": {"shoulder": {"neutral_us": 1531.2, "us_per_deg": 10.31, "direction": -1}},
//     "history": [{"version": 1, "at": "2026-12-17T19:02:11.000Z", "joint": "shoulder",
//                  "references": [{"angle_deg": 90, "pulse_us": 1531}, {"angle_deg": 135, "pulse_us": 1067}],
//                  "before": {...}, "after": {...}}]
//   }
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "arm/arm_config.hpp"
#include "calibration/servo_fit.hpp"
#include "common/result.hpp"
#include "common/time_text.hpp"

namespace armd::calibration {

struct ServoMapping {
    double neutral_us = 0.0;
    double us_per_rad = 0.0;
    int direction = 1;
};

struct CalibrationRecord {
    int version = 0;
    UtcTime at;
    std::string joint;
    std::array<ReferencePoint, 2> references{};
    ServoMapping before;
    ServoMapping after;
};

struct ServoCalibrationSection {
    std::map<std::string, ServoMapping> servos;  // by joint name
    std::vector<CalibrationRecord> history;

    int latest_version() const { return history.empty() ? 0 : history.back().version; }
};

ServoMapping mapping_of(const arm::ServoCalibration& calibration);

// From the config document; absent: empty. Error code "invalid_config", naming the field (an
// unknown joint, a mapping whose neutral pulse lies outside that joint's pulse range, ...).
Result<ServoCalibrationSection> parse_servo_calibration(const nlohmann::json& document, const arm::ArmConfig& nominal);
// The nominal arm with every measured servo laid over it.
arm::ArmConfig calibrated_arm(arm::ArmConfig nominal, const ServoCalibrationSection& section);
nlohmann::ordered_json servo_calibration_json(const ServoCalibrationSection& section);
nlohmann::ordered_json record_json(const CalibrationRecord& record);

// The section replaced in `file`, atomically, every other byte as it was. Error codes:
// "config_unreadable", "config_syntax", "config_unwritable".
Status save_servo_calibration(const std::filesystem::path& file, const ServoCalibrationSection& section);

}  // namespace armd::calibration
