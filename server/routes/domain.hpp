#pragma once
// What the routes translate to: the domain objects of one running appliance, each living as long
// as the process. The app owns them and fills this in; connecting to another URL replaces only
// the device's link.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "arm/arm_config.hpp"
#include "calibration/sensor_calibrator.hpp"
#include "calibration/servo_calibrator.hpp"
#include "common/result.hpp"
#include "device/device.hpp"
#include "flash/firmware_service.hpp"
#include "motion/motion_model.hpp"
#include "programs/program_service.hpp"
#include "sensor/sensor_config.hpp"
#include "sorting/sorting_service.hpp"
#include "store/history_reader.hpp"
#include "store/store.hpp"

namespace armd::routes {

struct Domain {
    boost::asio::any_io_executor executor;
    arm::ArmConfig arm;
    motion::MotionModel motion;
    sensor::SensorModel sensor;
    store::Store* store = nullptr;  // the writer, on the io_context
    store::HistoryReader* history = nullptr;  // the history's queries, on its own threads
    device::Device* device = nullptr;
    sorting::SortingService* sorting = nullptr;
    sorting::MotionExecutor* motion_exec = nullptr;  // every move of the arm, jobs' included
    programs::ProgramService* programs = nullptr;    // taught programs, their checks and runs
    flash::FirmwareService* firmware = nullptr;      // flashing the board from the page
    calibration::ServoCalibrator* calibrator = nullptr;  // the servos' guided calibration
    calibration::SensorCalibrator* sensor_calibrator = nullptr;  // the IR sensor's sweep
    std::string device_url;  // what the device connects to (or last connected to)
    // The table as the page draws it: sorting area, bins, placement areas.
    nlohmann::json layout = nlohmann::json::object();
    // The simulator's ground truth, and the supply current its servos draw now (mA); empty
    // unless the app runs the simulator.
    std::function<nlohmann::json()> sim_truth;
    std::function<double()> sim_current_ma;
    // The broker link's state (MqttState) for the status; empty unless armd publishes to MQTT.
    std::function<nlohmann::json()> mqtt_state;

    // The supply's figures now, for the status and the `supply` topic (supply_json).
    nlohmann::json supply() const;
    // Point the device at `url` (stops the old link first) or just stop the link. Error code
    // "job_running" while a job runs.
    std::function<boost::asio::awaitable<Status>(std::string url)> connect;
    std::function<Status()> disconnect;
};

}  // namespace armd::routes
