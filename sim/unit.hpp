#pragma once
// One real arm as it differs from the nominal config: no two AL5Ds are alike, and calibration
// exists for that difference, so the simulator can be built to a varied unit rather than to the
// config armd believes. docs/simulator.md "Units" gives the ranges and where they come from.
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <optional>

#include "arm/arm_config.hpp"
#include "common/result.hpp"
#include "sensor/sensor_config.hpp"

namespace armd::sim {

struct ServoVariation {
    double offset_rad = 0.0;  // the joint stands this far off its nominal angle at neutral
    double scale = 1.0;       // its true µs per radian, over the nominal
    bool reversed = false;    // a longer pulse turns it the other way than the config says
    // Where the joint's travel ends as built (true joint angles, min then max): a bracket or the
    // next link meets the frame, and the servo stalls there. None: nothing stops it inside the
    // pulses the board can give.
    std::optional<std::array<double, 2>> stops_rad;
};

// This sensor's curve: true volts = gain × nominal volts + offset_v, at every distance.
struct SensorVariation {
    double gain = 1.0;
    double offset_v = 0.0;
};

struct Unit {
    std::array<ServoVariation, arm::kJointCount> joints{};
    SensorVariation sensor;
};

// Drawn from `seed` within the ranges of docs/simulator.md "Units"; never reversed (a reversed
// servo is a build choice: give it in a unit file) and without end stops (no public source gives
// their spread: give them in a unit file). The same seed gives the same unit.
Unit unit_from_seed(unsigned seed, const sensor::IrCurve& nominal);

// {"joints": [5 × {"offset_deg", "scale", "reversed", "stops_deg": [min, max]}],
//  "sensor": {"gain", "offset_v"}}, every
// member optional but the list's length. Error codes: "unit_unreadable", "invalid_unit" (the
// message names the field).
Result<Unit> load_unit(const std::filesystem::path& file);
Result<Unit> parse_unit(const nlohmann::json& doc);
nlohmann::json unit_json(const Unit& unit);

// What --unit FILE or --unit-seed N (at most one of them) ask for, checked against the nominal
// sensor (true_sensor's error); nullopt for neither: the arm built exactly to the config.
Result<std::optional<Unit>> choose_unit(const std::optional<std::filesystem::path>& file,
                                        const std::optional<unsigned>& seed, const sensor::SensorModel& nominal);

// The arm and the sensor as the unit really is. Error invalid_unit for a sensor variation that
// would take the curve to 0 V or below somewhere.
arm::ArmConfig true_arm(arm::ArmConfig nominal, const Unit& unit);
Result<sensor::SensorModel> true_sensor(sensor::SensorModel nominal, const Unit& unit);

}  // namespace armd::sim
