#pragma once
// The running appliance: config, store, simulator (with --sim), device, sorting service (and its
// motion executor), the HTTP/WS server and the routes, wired together on one io_context.
#include <boost/asio/awaitable.hpp>
#include <boost/asio/io_context.hpp>
#include <memory>

#include "api/server.hpp"
#include "app/app_config.hpp"
#include "app/serve_options.hpp"
#include "calibration/servo_calibrator.hpp"
#include "flash/firmware_service.hpp"
#include "mqtt/cell_publisher.hpp"
#include "routes/domain.hpp"
#include "routes/metrics_feed.hpp"
#include "routes/topics.hpp"
#include "sim/sim_host.hpp"

namespace armd::app {

class Appliance {
public:
    // Loads and checks everything that can be refused before anything starts: config, scenario,
    // database (running jobs become interrupted), token (printed once when created).
    static Result<std::unique_ptr<Appliance>> create(boost::asio::io_context& io, const ServeOptions& options);
    ~Appliance();

    // Starts the simulator and the device (when there is one to connect to), then listens.
    Status start();
    std::uint16_t port() const { return server_->port(); }
    // Stops a running job (recorded as stopped; aborted if it does not stop in time), holds the
    // arm, closes the WebSockets and the link.
    boost::asio::awaitable<void> shutdown();

private:
    Appliance(boost::asio::io_context& io, const ServeOptions& options, AppConfig config, store::Store store,
              std::unique_ptr<store::HistoryReader> history, std::string token);
    boost::asio::awaitable<Status> connect(std::string url);
    void attach(std::string url);
    Status disconnect();
    // Error code "job_running"; otherwise motion is cancelled and the link closed.
    Status release_link(const std::string& why);
    // A new calibration in effect for the device, the planner and the routes. Error codes:
    // "job_running", "motion_running", "flash_running" (409).
    Status set_arm(const arm::ArmConfig& arm);
    Status set_sensor(const sensor::SensorModel& sensor);

    boost::asio::io_context& io_;
    ServeOptions options_;
    AppConfig config_;
    std::optional<sim::Scenario> scenario_;
    std::optional<sim::Unit> unit_;  // the simulated arm as built, when --unit or --unit-seed
    std::unique_ptr<sim::SimHost> sim_;
    store::Store store_;
    // The history's queries on their own threads; destroyed before the io_context (serve_command),
    // so every answer it posts finds the io_context still there.
    std::unique_ptr<store::HistoryReader> history_;
    // One device and one service for the life of the process: a connect to another URL
    // replaces the device's link, and taught poses and the baseline stay as the operator left them.
    std::unique_ptr<device::Device> device_;
    std::unique_ptr<sorting::SortingService> sorting_;
    std::unique_ptr<programs::ProgramService> programs_;
    std::unique_ptr<flash::FirmwareService> firmware_;
    std::unique_ptr<calibration::ServoCalibrator> calibrator_;
    std::unique_ptr<calibration::SensorCalibrator> sensor_calibrator_;
    routes::Domain domain_;
    std::unique_ptr<api::Server> server_;
    std::unique_ptr<routes::Topics> topics_;
    std::unique_ptr<routes::MetricsFeed> metrics_;
    std::optional<mqtt::MqttConfig> mqtt_config_;
    // This cell on the broker, when configured; last, so it goes first and says goodbye while
    // everything it reads is still there.
    std::unique_ptr<mqtt::CellPublisher> mqtt_;
    // The token this start created: printed once, in the page's address, when the server listens.
    std::string created_token_;
};

}  // namespace armd::app
