#pragma once
// The config file's "servo_calibration" section: this unit's servos as measured, laid over the
// arm section's nominal calibration (which stays as the arm was designed), and every
// calibration saved, with its date and result, oldest first. Measured are the neutral pulse, the
// scale and the direction (from two reference poses), and the pulse range (from the joint's end
// stops, backed off a margin, always inside the arm section's range); the neutral angle stays the
// arm section's. Versions count over both histories.
//
//   "servo_calibration": {
//     "servos": {"shoulder": {"neutral_us": 1531.2, "us_per_deg": 10.31, "direction": -1}},
//     "ranges": {"elbow": {"min_us": 812, "max_us": 2400}},
//     "history": [{"version": 1, "at": "2026-12-17T19:02:11.000Z", "joint": "shoulder",
//                  "references": [{"angle_deg": 90, "pulse_us": 1531}, {"angle_deg": 135, "pulse_us": 1067}],
//                  "before": {...}, "after": {...}}],
//     "end_history": [{"version": 2, "at": "...", "joint": "elbow", "end": "min", "stop_us": 782,
//                      "before": {"min_us": 750, "max_us": 2400}, "after": {"min_us": 812, "max_us": 2400}}]
//   }
#include <nlohmann/json.hpp>

#include <algorithm>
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

// The pulses a joint may be driven between.
struct PulseRange {
    double min_us = 0.0;
    double max_us = 0.0;
};

// A joint's end, by its angle: the min end is where its angle is least.
enum class End { min, max };

// One end stop marked: the pulse the board held at the stop and the range before and after.
struct EndRecord {
    int version = 0;
    UtcTime at;
    std::string joint;
    End end = End::min;
    double stop_us = 0.0;
    PulseRange before;
    PulseRange after;
};

struct ServoCalibrationSection {
    std::map<std::string, ServoMapping> servos;  // by joint name
    std::map<std::string, PulseRange> ranges;    // by joint name
    std::vector<CalibrationRecord> history;
    std::vector<EndRecord> end_history;

    int latest_version() const {
        return std::max(history.empty() ? 0 : history.back().version, end_history.empty() ? 0 : end_history.back().version);
    }
};

const char* end_name(End end);

ServoMapping mapping_of(const arm::ServoCalibration& calibration);

// From the config document; absent: empty. Error code "invalid_config", naming the field (an
// unknown joint, a mapping whose neutral pulse lies outside that joint's pulse range, ...).
Result<ServoCalibrationSection> parse_servo_calibration(const nlohmann::json& document, const arm::ArmConfig& nominal);
// The nominal arm with every measured servo laid over it: its mapping, and its pulse range with
// the joint's angle limits narrowed to what that range reaches.
arm::ArmConfig calibrated_arm(arm::ArmConfig nominal, const ServoCalibrationSection& section);
nlohmann::ordered_json servo_calibration_json(const ServoCalibrationSection& section);
nlohmann::ordered_json record_json(const CalibrationRecord& record);
nlohmann::ordered_json end_record_json(const EndRecord& record);
nlohmann::ordered_json range_json(const PulseRange& range);

// The section replaced in `file`, atomically, every other byte as it was. Error codes:
// "config_unreadable", "config_syntax", "config_unwritable".
Status save_servo_calibration(const std::filesystem::path& file, const ServoCalibrationSection& section);

}  // namespace armd::calibration
