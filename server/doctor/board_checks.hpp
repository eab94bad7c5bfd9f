#pragma once
// `armd doctor`: is this board ready to sort? Each check says what it found and, when it fails,
// what to do. Nothing here moves the arm: the board is asked for its banner, settings, status and
// sensor readings only.
#include <boost/asio/awaitable.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/calibration_section.hpp"
#include "calibration/sensor_calibration_section.hpp"
#include "device/board_settings.hpp"
#include "device/device.hpp"

namespace armd::doctor {

struct Check {
    std::string name;   // port, board, firmware, reset_cause, settings, servos, sensor, calibration
    bool ok = false;
    std::string found;  // what the check saw
    std::string fix;    // what to do, when not ok
};

struct Expectations {
    std::optional<std::string> firmware_version;  // the image this armd ships
    device::BoardSettings settings;               // what the config says the board should hold
};

// The servos' and the sensor's calibration, the config's servo_calibration and
// sensor_calibration sections. They live in the config, not on the board, and the limits armd
// writes into EEPROM follow the config at every connect: a flash cannot make them stale. What is
// checked is that every joint was measured on this arm and its sensor swept.
struct CalibrationState {
    std::vector<std::string> unmeasured;  // joints still on the config's nominal figures
    std::vector<std::string> stopped;     // joints whose end stops are marked: not required
    int version = 0;                      // of the latest servo calibration saved, 0 for none
    std::string saved_at;                 // when, ISO 8601
    int sensor_version = 0;               // of the latest sweep saved, 0 for none
    std::string sensor_saved_at;
};
CalibrationState calibration_state(const calibration::ServoCalibrationSection& servos,
                                   const calibration::SensorCalibrationSection& sensor);
Check check_calibration(const CalibrationState& state);

// The port, before anything opens it (an open resets the board): there, accessible, free.
Check check_port(const std::string& port);

// The board checks on a device that is connecting or connected. A board that does not come up
// ends the list there: its other checks could only fail for the same reason.
boost::asio::awaitable<std::vector<Check>> check_board(device::Device& device, const Expectations& expected);

}  // namespace armd::doctor
