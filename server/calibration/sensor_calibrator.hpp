#pragma once
// The IR sensor's calibration, with the arm as the gauge: one sweep at a time over the empty
// sorting area (sorting/sensor_sweep.hpp), each point published as it is read, then the fit
// (sensor/curve_fit.hpp). A good fit is put in effect at once, saved with its points and
// residuals into the config's sensor_calibration section, and the baseline is measured again
// through the new curve, since the old one was read through the old curve. Afterwards, a gauge
// block of known height can be measured as a sort would, and the check kept in the section.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>

#include "calibration/sensor_calibration_section.hpp"
#include "device/observers.hpp"
#include "sorting/sorting_service.hpp"

namespace armd::calibration {

enum class SweepState { idle, sweeping, succeeded, failed };
const char* to_string(SweepState state);

struct SweepStatus {
    SweepState state = SweepState::idle;
    std::vector<sensor::SweepPoint> points = {};  // read so far, in order
    std::size_t total = 0;                        // the sweep's stops
    std::optional<SweepRecord> saved = {};        // the fit, once saved
    std::optional<double> baseline_m = {};        // measured again after the fit
    std::optional<Error> error = {};
    std::optional<std::chrono::system_clock::time_point> started_at = {};
    std::optional<std::chrono::system_clock::time_point> finished_at = {};
};

class SensorCalibrator {
public:
    // Puts a sensor model in effect for every later reading; its error leaves the old one.
    using ApplyFn = std::function<Status(const sensor::SensorModel&)>;

    SensorCalibrator(boost::asio::any_io_executor executor, sorting::SortingService& sorting,
                     std::filesystem::path config_file, sensor::SensorModel nominal, SensorCalibrationSection saved,
                     ApplyFn apply);

    // Starts a sweep in the background. Error codes: "sweep_running", "job_running" (409),
    // plan_sensor_sweep's (checked before anything moves).
    Status start();
    bool busy() const { return status_.state == SweepState::sweeping; }
    // The block on the area measured and the check saved. Error codes: "sweep_running",
    // SortingService::measure_gauge's, "config_unreadable", "config_syntax", "config_unwritable".
    boost::asio::awaitable<Result<GaugeCheck>> check_gauge(double height_m);
    const SweepStatus& status() const { return status_; }
    const SensorCalibrationSection& section() const { return section_; }
    // The sensor section as written: the curve every fit starts from.
    const sensor::SensorModel& typical() const { return nominal_; }
    device::Subscription subscribe(std::function<void(const SweepStatus&)> observer) {
        return observers_.subscribe(std::move(observer));
    }

private:
    boost::asio::awaitable<void> run(std::vector<sorting::SweepStop> stops);
    Result<SweepRecord> fit_and_save(const sorting::SweepResult& swept);
    void finish(std::optional<Error> error);

    boost::asio::any_io_executor executor_;
    sorting::SortingService& sorting_;
    std::filesystem::path config_file_;
    sensor::SensorModel nominal_;
    SensorCalibrationSection section_;
    ApplyFn apply_;
    SweepStatus status_;
    device::Observers<SweepStatus> observers_;
};

}  // namespace armd::calibration
