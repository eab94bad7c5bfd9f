#pragma once
// The whole stack in-process: the simulated arm (firmware core, world) on its own thread behind
// a real pty, the Device, motion, a real SQLite file in a fresh temporary directory, and the
// SortingService, all driven from the test's io_context. Tests wait on events, never on time;
// the only clock is the deadline that fails a test that hangs.
#include <gtest/gtest.h>

#include <boost/asio/awaitable.hpp>
#include <boost/asio/io_context.hpp>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>

#include "device/device.hpp"
#include "sim/sim_host.hpp"
#include "sorting/sorting_service.hpp"
#include "store/store.hpp"

// ASSERT_* returns, which a coroutine may not: this one co_returns.
#define CO_ASSERT(condition)                                   \
    if (!(condition)) {                                        \
        ADD_FAILURE() << "assertion failed: " #condition;      \
        co_return;                                             \
    }

namespace armd::sorting::testing {

struct StackOptions {
    std::string scenario;          // a file name in tests/sorting/scenarios or config/scenarios
    double time_factor = 20.0;     // simulated seconds per wall second (a quarter of it under ASan)
    std::function<void(SortingConfig&)> adjust;  // changes to the shipped config before the service starts
    device::BoardKind board = device::BoardKind::botboarduino;  // which board the simulator is
};

// For suites run on both boards: the test name's suffix.
std::string board_name(const ::testing::TestParamInfo<device::BoardKind>& info);

class Stack {
public:
    explicit Stack(StackOptions options);
    explicit Stack(std::string scenario) : Stack(StackOptions{std::move(scenario), 20.0, {}}) {}
    ~Stack();

    // Runs body on the io_context until it returns; a body still running at the deadline fails.
    void run(std::function<boost::asio::awaitable<void>()> body, std::chrono::seconds deadline);

    boost::asio::awaitable<void> connect();
    // Starts a job and waits for its end.
    boost::asio::awaitable<JobSnapshot> run_job(JobParams params);
    // Resumes at the first job snapshot the predicate accepts.
    boost::asio::awaitable<JobSnapshot> until_job(std::function<bool(const JobSnapshot&)> accept);

    nlohmann::json truth() { return sim_->truth(); }
    sim::SimHost& sim() { return *sim_; }
    SortingService& service() { return *service_; }
    store::Store& store() { return *store_; }
    device::Device& device() { return *device_; }
    const arm::ArmConfig& arm() const { return arm_; }
    const std::filesystem::path& config_file() const { return config_file_; }

    // Every object row of a job, oldest first.
    std::vector<store::SortedObject> objects_of(std::int64_t job_id);

private:
    boost::asio::io_context io_;
    std::filesystem::path dir_;
    std::filesystem::path config_file_;
    arm::ArmConfig arm_;
    sensor::SensorModel sensor_;
    std::unique_ptr<sim::SimHost> sim_;
    std::unique_ptr<device::Device> device_;
    std::unique_ptr<store::Store> store_;
    std::unique_ptr<SortingService> service_;
};

// The class the simulator's truth implies: tall when the top is closer to the sensor than the
// threshold, i.e. taller than baseline - threshold.
store::HeightClass true_class(double height_mm, const Thresholds& thresholds);

}  // namespace armd::sorting::testing
