#pragma once
// What the server calls: jobs (one at a time), their controls, teaching poses, calibrating the
// baseline, the events of these, and the motion executor every move of the arm goes through. Everything runs on the server's io_context thread; the job
// itself is a coroutine spawned there. Destroy the service only when no job runs (abort() and
// wait_until_idle() first): a job's coroutine uses the service's device, store and config.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string_view>

#include "common/result.hpp"
#include "device/device.hpp"
#include "device/observers.hpp"
#include "motion/motion_model.hpp"
#include "sensor/sensor_config.hpp"
#include "sorting/job.hpp"
#include "sorting/job_runner.hpp"
#include "sorting/motion_executor.hpp"
#include "sorting/sensor_sweep.hpp"
#include "sorting/sort_cycle.hpp"
#include "sorting/sorting_config.hpp"
#include "store/store.hpp"

namespace armd::sorting {

using device::Subscription;

// Error "keep_out" when a pose the mode goes to (the measure pose, its destinations) is in a
// keep-out zone or too near the table; the message names the pose.
Status mode_poses_clear(const SortingConfig& config, const arm::Geometry& geometry, SortMode mode);

class SortingService {
public:
    // config_file is where teach_pose() and calibrate_baseline() save the two sections.
    SortingService(boost::asio::any_io_executor executor, device::Device& device, store::Store& store,
                   motion::MotionModel model, sensor::SensorModel sensor, SortingConfig config,
                   std::filesystem::path config_file);
    ~SortingService();
    SortingService(const SortingService&) = delete;
    SortingService& operator=(const SortingService&) = delete;

    // Creates the job in the store and starts it. Error codes: "job_running" (a job or the
    // calibration runs: 409), "motion_running" (an operator's move or jog: 409), "invalid_parameters", "link_down", "stopped" (the board is in
    // Estop or Alarm: 422), and the store's.
    Result<JobSnapshot> start_job(const JobParams& params);
    // Error codes: "no_job" (none runs: 409), "invalid_transition" (409).
    Result<JobSnapshot> pause();
    Result<JobSnapshot> resume();
    Result<JobSnapshot> stop();
    // Holds the arm now and ends the job as aborted. Error code "no_job".
    boost::asio::awaitable<Result<JobSnapshot>> abort();
    // The board's emergency stop, whether or not a job runs; a running job ends as aborted, an
    // operator's move is cancelled.
    // The snapshot is the aborted job's, if there was one.
    boost::asio::awaitable<Result<std::optional<JobSnapshot>>> emergency_stop();

    // The running job, else the last one to end in this process, else nothing.
    std::optional<JobSnapshot> current_job() const;
    bool busy() const;
    // Resumes once no job runs; the snapshot of the job that was running, if one was.
    boost::asio::awaitable<std::optional<JobSnapshot>> wait_until_idle();

    Subscription subscribe_jobs(std::function<void(const JobSnapshot&)> observer);
    Subscription subscribe_objects(std::function<void(const store::SortedObject&)> observer);
    // An object found in the jaws at a job's start, before the job deals with it.
    Subscription subscribe_carried(std::function<void(const CarriedObjectEvent&)> observer);
    // Each placed object's cycle once the arm is back at the measure pose.
    Subscription subscribe_cycles(std::function<void(const CycleTimeEvent&)> observer);

    // Sets the named pose (kPoseNames) from the arm's current joints and gripper, and saves the
    // config. Error codes: "unknown_pose" (404), "job_running", "position_unknown" (a limp or
    // never-commanded servo), "invalid_config" (outside the limits), "config_unwritable".
    Result<TaughtPose> teach_pose(std::string_view name);
    // Measures the empty area from the measure pose and saves it as the baseline (metres).
    boost::asio::awaitable<Result<double>> calibrate_baseline();
    // A gauge block on the area measured as a sort would measure it, under a claim like the
    // baseline's. Error codes: "job_running", "motion_running", measure_gauge's.
    boost::asio::awaitable<Result<ObjectReading>> measure_gauge();

    // A new calibration of the arm, in effect for every later move, pose and measurement, as it
    // would be after a restart. Error codes: "job_running", "motion_running" (409),
    // "invalid_settings" (the motion model refuses it).
    Status set_arm(const arm::ArmConfig& arm);
    // This sensor's curve, in effect for every later reading. Error code "job_running".
    Status set_sensor(sensor::SensorModel sensor);
    // The sensor's sweep over the empty area through `stops` (plan_sensor_sweep), under the arm's
    // claim like the baseline's. Error codes: "job_running", "motion_running", the sweep's.
    boost::asio::awaitable<Result<SweepResult>> sweep_sensor(
        std::vector<SweepStop> stops, std::function<void(const sensor::SweepPoint&, std::size_t index, std::size_t total)> on_point);

    // Adds the zone, or replaces the one of its name; removes the named one. Each is in effect
    // at once and saved into the config's keep_out section. Error codes: set_keep_out's
    // ("job_running", "motion_running", "invalid_keep_out", "zone_occupied"), "unknown_zone"
    // (404), the config file's.
    Status put_zone(motion::KeepOutZone zone);
    Status remove_zone(std::string_view name);
    const motion::KeepOut& keep_out() const { return motion_.keep_out(); }

    const SortingConfig& config() const { return config_; }
    const sensor::SensorModel& sensor() const { return sensor_; }
    device::Device& device() { return device_; }
    store::Store& store() { return store_; }
    // The events of a job another service runs under its own claim (a program's sort cycle),
    // published as this service's own: the job and object topics show them.
    JobEvents published_events();
    const motion::MotionModel& model() const { return model_; }
    MotionExecutor& motion() { return motion_; }
    // For GET /api/poses: every pose in joints (deg) and its grip point (mm), the slot grids,
    // and the thresholds.
    nlohmann::ordered_json poses_json() const;

private:
    void on_transition(const JobSnapshot& snapshot);
    Status change_keep_out(motion::KeepOut keep_out);

    boost::asio::any_io_executor executor_;
    device::Device& device_;
    store::Store& store_;
    motion::MotionModel model_;
    sensor::SensorModel sensor_;
    SortingConfig config_;
    std::filesystem::path config_file_;
    MotionExecutor motion_;
    std::shared_ptr<JobRunner> job_;
    std::optional<JobSnapshot> last_;
    bool calibrating_ = false;
    device::Observers<JobSnapshot> job_observers_;
    device::Observers<store::SortedObject> object_observers_;
    device::Observers<CarriedObjectEvent> carried_observers_;
    device::Observers<CycleTimeEvent> cycle_observers_;
    device::Observers<std::optional<JobSnapshot>> idle_observers_;
};

}  // namespace armd::sorting
