#include "sorting/sorting_service.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "arm/kinematics.hpp"
#include "common/log.hpp"
#include "sorting/baseline_calibration.hpp"
#include "sorting/job_runner.hpp"
#include "sorting/keep_out_section.hpp"

namespace armd::sorting {
namespace {

using boost::asio::awaitable;

// The coroutine owns what the job needs beyond the service: its runner and its claim on the arm,
// released when the job has ended.
awaitable<void> run_job(std::shared_ptr<JobRunner> runner, std::shared_ptr<MotionClaim> claim) {
    co_await runner->run();
    (void)claim;
}

Error no_job() { return make_error("no_job", "no job is running"); }

}  // namespace

SortingService::SortingService(boost::asio::any_io_executor executor, device::Device& device, store::Store& store,
                               motion::MotionModel model, sensor::SensorModel sensor, SortingConfig config,
                               std::filesystem::path config_file)
    : executor_(std::move(executor)),
      device_(device),
      store_(store),
      model_(std::move(model)),
      sensor_(std::move(sensor)),
      config_(std::move(config)),
      config_file_(std::move(config_file)),
      motion_(executor_, device, model_, config_.keep_out) {}

SortingService::~SortingService() {
    if (job_) job_->abort(make_error("interrupted", "the service shut down"));
}

bool SortingService::busy() const { return job_ != nullptr || calibrating_; }

Status SortingService::set_arm(const arm::ArmConfig& arm) {
    if (busy()) return make_error("job_running", "a job or the baseline calibration is running; stop it first");
    auto model = motion::make_motion_model(arm, model_.settings);
    if (!model) return model.error();
    if (auto set = motion_.set_model(*model); !set) return set;
    model_ = std::move(model).value();
    return Ok{};
}

Status SortingService::set_sensor(sensor::SensorModel sensor) {
    if (busy()) return make_error("job_running", "a job or a calibration is running; stop it first");
    sensor_ = std::move(sensor);
    return Ok{};
}

awaitable<Result<SweepResult>> SortingService::sweep_sensor(
    std::vector<SweepStop> stops, std::function<void(const sensor::SweepPoint&, std::size_t, std::size_t)> on_point) {
    if (busy()) co_return make_error("job_running", "the sensor cannot be swept while a job or a calibration runs");
    auto claim = motion_.claim_for_job();
    if (!claim) co_return claim.error();
    calibrating_ = true;
    auto swept = co_await run_sensor_sweep(SortContext{device_, motion_, **claim, model_, sensor_, config_}, stops,
                                           on_point);
    calibrating_ = false;
    co_return swept;
}

std::optional<JobSnapshot> SortingService::current_job() const {
    if (job_) return job_->snapshot();
    return last_;
}

// Checked when a job starts: a zone drawn over a bin refuses the job at once rather than with an
// object in the jaws. The paths between the poses are checked as each cycle plans them.
Status mode_poses_clear(const SortingConfig& config, const arm::Geometry& geometry, SortMode mode) {
    const auto& p = config.poses;
    std::vector<std::pair<const char*, const TaughtPose*>> poses = {{"measure", &p.measure}};
    switch (mode) {
        case SortMode::bucket: poses.push_back({"bucket", &p.bucket}); break;
        case SortMode::by_bucket: poses.insert(poses.end(), {{"bucket_left", &p.bucket_left}, {"bucket_right", &p.bucket_right}}); break;
        case SortMode::by_area: poses.insert(poses.end(), {{"area_short", &p.area_short.slot0}, {"area_tall", &p.area_tall.slot0}}); break;
    }
    for (const auto& [name, pose] : poses) {
        if (auto clear = motion::check_pose(geometry, config.keep_out, pose->q); !clear) {
            Error refused = clear.error();
            refused.message = "the " + std::string(name) + " pose: " + refused.message;
            return refused;
        }
    }
    return Ok{};
}


Result<JobSnapshot> SortingService::start_job(const JobParams& params) {
    if (busy()) return make_error("job_running", "a job is running: stop or abort it first");
    if (auto valid = validate(params); !valid) return valid.error();
    if (auto clear = mode_poses_clear(config_, model_.arm.geometry, params.mode); !clear) return clear.error();
    if (auto fault = device_fault(device_.state())) return *fault;
    auto claim = motion_.claim_for_job();
    if (!claim) return claim.error();
    auto job = store_.create_job(to_int(params.mode), to_json(params), store::timestamp_now());
    if (!job) return job.error();
    JobSnapshot snapshot;
    snapshot.id = job->id;
    snapshot.params = params;
    snapshot.started_at = job->started_at;
    JobEvents events = published_events();
    events.transition = [this](const JobSnapshot& s) { on_transition(s); };
    job_ = std::make_shared<JobRunner>(SortContext{device_, motion_, **claim, model_, sensor_, config_}, store_,
                                       snapshot, std::move(events));
    log::info("sorting.job_start", {{"job", snapshot.id}, {"mode", to_int(params.mode)}});
    job_observers_.publish(job_->snapshot());
    boost::asio::co_spawn(executor_, run_job(job_, std::move(*claim)), boost::asio::detached);
    return job_->snapshot();
}

void SortingService::on_transition(const JobSnapshot& snapshot) {
    const bool ended = is_final(snapshot.state);
    if (ended) {
        last_ = snapshot;
        job_.reset();
        log::info("sorting.job_end", {{"job", snapshot.id},
                                      {"status", std::string(to_string(snapshot.state))},
                                      {"message", snapshot.message}});
    }
    job_observers_.publish(snapshot);
    if (ended) idle_observers_.publish(snapshot);
}

Result<JobSnapshot> SortingService::pause() {
    if (!job_) return no_job();
    if (auto done = job_->pause(); !done) return done.error();
    return job_->snapshot();
}

Result<JobSnapshot> SortingService::resume() {
    if (!job_) return no_job();
    if (auto done = job_->resume(); !done) return done.error();
    return job_->snapshot();
}

Result<JobSnapshot> SortingService::stop() {
    if (!job_) return no_job();
    if (auto done = job_->stop(); !done) return done.error();
    return job_->snapshot();
}

awaitable<std::optional<JobSnapshot>> SortingService::wait_until_idle() {
    if (!job_) co_return std::nullopt;
    CancelToken idle(executor_);
    std::optional<JobSnapshot> ended;
    auto subscription = idle_observers_.subscribe([&](const std::optional<JobSnapshot>& s) {
        ended = s;
        idle.notify();
    });
    while (job_) co_await idle.wait(std::chrono::steady_clock::time_point::max());
    co_return ended;
}

awaitable<Result<JobSnapshot>> SortingService::abort() {
    if (!job_) co_return no_job();
    job_->abort(make_error("aborted", "aborted by request"));
    if (auto held = co_await device_.hold(); !held)
        log::warn("sorting.abort_hold", {{"error", held.error().message}});
    // The job may have ended while the hold was on the line: its final snapshot is last_ either way.
    co_await wait_until_idle();
    co_return *last_;
}

awaitable<Result<std::optional<JobSnapshot>>> SortingService::emergency_stop() {
    // The job is told first: the move the stop cuts short then fails because the job was aborted,
    // and the job ends aborted, not in error.
    const bool had_job = static_cast<bool>(job_);
    if (had_job) job_->abort(make_error("emergency_stop", "emergency stop"));
    motion_.cancel(make_error("stopped", "emergency stop"));
    auto stopped = co_await device_.emergency_stop();
    std::optional<JobSnapshot> ended;
    if (had_job) {
        co_await wait_until_idle();
        ended = last_;
    }
    if (!stopped) co_return stopped.error();
    co_return ended;
}

JobEvents SortingService::published_events() {
    return {[this](const JobSnapshot& s) { job_observers_.publish(s); },
            [this](const store::SortedObject& o) { object_observers_.publish(o); },
            [this](const CarriedObjectEvent& c) { carried_observers_.publish(c); },
            [this](const CycleTimeEvent& c) { cycle_observers_.publish(c); }};
}

Subscription SortingService::subscribe_jobs(std::function<void(const JobSnapshot&)> observer) {
    return job_observers_.subscribe(std::move(observer));
}

Subscription SortingService::subscribe_objects(std::function<void(const store::SortedObject&)> observer) {
    return object_observers_.subscribe(std::move(observer));
}

Subscription SortingService::subscribe_carried(std::function<void(const CarriedObjectEvent&)> observer) {
    return carried_observers_.subscribe(std::move(observer));
}

Subscription SortingService::subscribe_cycles(std::function<void(const CycleTimeEvent&)> observer) {
    return cycle_observers_.subscribe(std::move(observer));
}

Result<TaughtPose> SortingService::teach_pose(std::string_view name) {
    SortingConfig updated = config_;
    TaughtPose* pose = find_pose(updated.poses, name);
    if (!pose) return make_error("unknown_pose", "no pose is called " + std::string(name));
    if (busy()) return make_error("job_running", "poses cannot be taught while a job runs");
    const auto& s = device_.state();
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& q = s.joint_rad[static_cast<std::size_t>(i)];
        if (!q) return make_error("position_unknown", model_.arm.joints[static_cast<std::size_t>(i)].name +
                                                          " has no known position");
        const auto& joint = model_.arm.joints[static_cast<std::size_t>(i)];
        if (!joint.limits.contains(*q, 1e-6))
            return make_error("invalid_config", "poses." + std::string(name) + ": " + joint.name +
                                                    " is outside its limits");
        pose->q[i] = *q;
    }
    if (!s.gripper_width_m) return make_error("position_unknown", "the gripper has no known position");
    pose->gripper_width_m = *s.gripper_width_m;
    if (auto saved = save_sorting_config(config_file_, updated); !saved) return saved.error();
    const TaughtPose taught = *pose;
    config_ = std::move(updated);
    log::info("sorting.pose_taught", {{"pose", std::string(name)}});
    return taught;
}

Status SortingService::change_keep_out(motion::KeepOut keep_out) {
    if (busy()) return make_error("job_running", "keep-out zones cannot change while a job runs");
    motion::KeepOut before = motion_.keep_out();
    if (auto set = motion_.set_keep_out(keep_out); !set) return set;
    if (auto saved = save_keep_out(config_file_, keep_out); !saved) {
        (void)motion_.set_keep_out(std::move(before));
        return saved;
    }
    config_.keep_out = std::move(keep_out);
    return Ok{};
}

Status SortingService::put_zone(motion::KeepOutZone zone) {
    motion::KeepOut updated = motion_.keep_out();
    auto same = std::ranges::find(updated.zones, zone.name, &motion::KeepOutZone::name);
    const std::string name = zone.name;
    if (same != updated.zones.end()) *same = std::move(zone);
    else updated.zones.push_back(std::move(zone));
    if (auto changed = change_keep_out(std::move(updated)); !changed) return changed;
    log::info("sorting.keep_out_zone_set", {{"zone", name}});
    return Ok{};
}

Status SortingService::remove_zone(std::string_view name) {
    motion::KeepOut updated = motion_.keep_out();
    if (std::erase_if(updated.zones, [&](const auto& zone) { return zone.name == name; }) == 0)
        return make_error("unknown_zone", "no keep-out zone is called " + std::string(name));
    if (auto changed = change_keep_out(std::move(updated)); !changed) return changed;
    log::info("sorting.keep_out_zone_removed", {{"zone", std::string(name)}});
    return Ok{};
}

awaitable<Result<double>> SortingService::calibrate_baseline() {
    if (busy()) co_return make_error("job_running", "the baseline cannot be calibrated while a job runs");
    auto claim = motion_.claim_for_job();
    if (!claim) co_return claim.error();
    calibrating_ = true;
    auto baseline = co_await measure_baseline(SortContext{device_, motion_, **claim, model_, sensor_, config_});
    calibrating_ = false;
    if (!baseline) co_return baseline.error();
    SortingConfig updated = config_;
    updated.settings.thresholds.baseline_m = *baseline;
    if (auto saved = save_sorting_config(config_file_, updated); !saved) co_return saved.error();
    config_ = std::move(updated);
    log::info("sorting.baseline", {{"baseline_mm", *baseline * 1000}});
    co_return *baseline;
}

awaitable<Result<ObjectReading>> SortingService::measure_gauge() {
    if (busy()) co_return make_error("job_running", "a gauge cannot be measured while a job or a calibration runs");
    auto claim = motion_.claim_for_job();
    if (!claim) co_return claim.error();
    calibrating_ = true;
    auto measured = co_await sorting::measure_gauge(SortContext{device_, motion_, **claim, model_, sensor_, config_});
    calibrating_ = false;
    co_return measured;
}

nlohmann::ordered_json SortingService::poses_json() const {
    auto poses = poses_to_json(config_.poses);
    for (const std::string_view name : kPoseNames) {
        const Eigen::Vector3d p = arm::grip_frame(model_.arm.geometry, find_pose(config_.poses, name)->q).translation();
        poses[std::string(name)]["grip_mm"] = {std::round(p.x() * 1e4) / 10, std::round(p.y() * 1e4) / 10,
                                               std::round(p.z() * 1e4) / 10};
    }
    const auto settings = sorting_settings_to_json(config_.settings);
    return {{"poses", poses}, {"thresholds", settings["thresholds"]}};
}

}  // namespace armd::sorting
