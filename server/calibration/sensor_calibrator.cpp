#include "calibration/sensor_calibrator.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>

namespace armd::calibration {

namespace asio = boost::asio;

const char* to_string(SweepState state) {
    switch (state) {
    case SweepState::idle: return "idle";
    case SweepState::sweeping: return "sweeping";
    case SweepState::succeeded: return "succeeded";
    case SweepState::failed: return "failed";
    }
    return "idle";
}

SensorCalibrator::SensorCalibrator(asio::any_io_executor executor, sorting::SortingService& sorting,
                                   std::filesystem::path config_file, sensor::SensorModel nominal,
                                   SensorCalibrationSection saved, ApplyFn apply)
    : executor_(std::move(executor)),
      sorting_(sorting),
      config_file_(std::move(config_file)),
      nominal_(std::move(nominal)),
      section_(std::move(saved)),
      apply_(std::move(apply)) {}

asio::awaitable<Result<GaugeCheck>> SensorCalibrator::check_gauge(double height_m) {
    if (busy()) co_return make_error("sweep_running", "the sensor is being swept");
    auto measured = co_await sorting_.measure_gauge();
    if (!measured) co_return measured.error();
    const GaugeCheck check{.at = utc_now(),
                           .sweep_version = section_.latest_version(),
                           .height_m = height_m,
                           .measured_m = measured->height_m,
                           .distance_m = measured->distance_m,
                           .raised = measured->raised};
    SensorCalibrationSection next = section_;
    next.checks.push_back(check);
    if (auto saved = save_sensor_calibration(config_file_, next); !saved) co_return saved.error();
    section_ = std::move(next);
    co_return check;
}

Status SensorCalibrator::start() {
    if (busy()) return make_error("sweep_running", "the sensor's sweep is already running");
    if (sorting_.busy()) return make_error("job_running", "a job or a calibration is running; stop it first");
    auto stops = sorting::plan_sensor_sweep(sorting_.model(), sorting_.config().poses.measure);
    if (!stops) return stops.error();
    status_ = SweepStatus{.state = SweepState::sweeping, .started_at = std::chrono::system_clock::now()};
    observers_.publish(status_);
    asio::co_spawn(executor_, run(std::move(stops).value()), asio::detached);
    return Ok{};
}

asio::awaitable<void> SensorCalibrator::run(std::vector<sorting::SweepStop> stops) {
    auto swept = co_await sorting_.sweep_sensor(std::move(stops), [this](const sensor::SweepPoint& point, std::size_t, std::size_t total) {
        status_.points.push_back(point);
        status_.total = total;
        observers_.publish(status_);
    });
    if (!swept) co_return finish(swept.error());
    auto saved = fit_and_save(*swept);
    if (!saved) co_return finish(saved.error());
    status_.saved = *saved;
    auto baseline = co_await sorting_.calibrate_baseline();
    if (!baseline)
        co_return finish(make_error(baseline.error().code, "the sensor's curve is saved, but measuring the baseline "
                                                           "through it failed: " + baseline.error().message));
    status_.baseline_m = *baseline;
    finish(std::nullopt);
}

Result<SweepRecord> SensorCalibrator::fit_and_save(const sorting::SweepResult& swept) {
    auto fit = sensor::fit_sensor(swept.points, nominal_.curve);
    if (!fit) return fit.error();
    SensorCalibrationSection next = section_;
    next.gain = fit->gain;
    next.offset_v = fit->offset_v;
    next.history.push_back({section_.latest_version() + 1, utc_now(), *fit, swept.arm_time_s});
    auto model = calibrated_sensor(nominal_, next);
    if (!model) return model.error();
    auto before = calibrated_sensor(nominal_, section_);
    if (auto applied = apply_(*model); !applied) return applied.error();
    if (auto written = save_sensor_calibration(config_file_, next); !written) {
        if (before) (void)apply_(*before);
        return written.error();
    }
    section_ = std::move(next);
    return section_.history.back();
}

void SensorCalibrator::finish(std::optional<Error> error) {
    status_.finished_at = std::chrono::system_clock::now();
    status_.state = error ? SweepState::failed : SweepState::succeeded;
    status_.error = std::move(error);
    observers_.publish(status_);
}

}  // namespace armd::calibration
