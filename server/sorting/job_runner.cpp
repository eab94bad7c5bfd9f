#include "sorting/job_runner.hpp"

#include "device/command_error.hpp"
#include "sorting/plan_runner.hpp"

namespace armd::sorting {
namespace {

using boost::asio::awaitable;


std::string describe(const Error& e) { return e.code + ": " + e.message; }

std::array<double, 5> release_joints(const motion::ArmState& at) {
    std::array<double, 5> q{};
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = at.q[static_cast<Eigen::Index>(i)];
    return q;
}

// A full placement area is the job's natural end for mode 3, not a fault; a lost link or a board
// that restarted cut the job off rather than failing it.
JobState final_state(const Error& e) {
    if (e.code == "area_full") return JobState::stopped;
    if (e.code == device::errors::link_down || e.code == device::errors::board_reset) return JobState::interrupted;
    return JobState::error;
}

}  // namespace

JobRunner::JobRunner(SortContext context, store::Store& store, JobSnapshot snapshot, JobEvents events)
    : ctx_(context),
      store_(store),
      snapshot_(std::move(snapshot)),
      events_(std::move(events)),
      cycle_(context),
      destinations_(context.model.arm, context.config.poses, snapshot_.params.mode) {}

Status JobRunner::control(JobControl control) {
    const auto next = after_control(snapshot_.state, control, "a job");
    if (!next) return next.error();
    set_state(*next);
    // A resume or a stop wakes the job where it waits at its safe point.
    if (control != JobControl::pause) ctx_.claim.token.notify();
    return Ok{};
}

void JobRunner::abort(Error why) { ctx_.claim.token.cancel(std::move(why)); }

void JobRunner::set_state(JobState state) {
    snapshot_.state = state;
    events_.transition(snapshot_);
}

void JobRunner::set_phase(JobPhase phase) {
    if (snapshot_.phase == phase) return;
    snapshot_.phase = phase;
    events_.transition(snapshot_);
}

void JobRunner::finish(JobState state, std::string message) {
    snapshot_.state = state;
    snapshot_.phase = JobPhase::idle;
    snapshot_.message = std::move(message);
    snapshot_.ended_at = store::timestamp_now();
    if (auto ended = store_.finish_job(snapshot_.id, job_status(state), snapshot_.message, *snapshot_.ended_at);
        !ended)
        snapshot_.message += " (not saved: " + ended.error().message + ")";
    events_.transition(snapshot_);
}

awaitable<void> JobRunner::run() {
    const Status ended = co_await sort_objects();
    if (ctx_.claim.token.cancelled()) {
        finish(JobState::aborted, ctx_.claim.token.cancelled()->message);
    } else if (!ended) {
        finish(final_state(ended.error()), ended.error().code == "area_full" ? ended.error().message : describe(ended.error()));
    } else if (completed_) {
        finish(JobState::completed, *completed_);
    } else {
        finish(JobState::stopped, "stopped by request after " + std::to_string(snapshot_.sorted()) + " objects");
    }
}

bool JobRunner::done_counting() const {
    return snapshot_.params.count && snapshot_.sorted() >= *snapshot_.params.count;
}

awaitable<Status> JobRunner::safe_point() {
    if (snapshot_.state == JobState::pausing) set_state(JobState::paused);
    while (snapshot_.state == JobState::paused && !ctx_.claim.token.cancelled()) {
        set_phase(JobPhase::idle);
        co_await ctx_.claim.token.wait(std::chrono::steady_clock::time_point::max());
    }
    if (ctx_.claim.token.cancelled()) co_return *ctx_.claim.token.cancelled();
    co_return Ok{};
}

awaitable<Status> JobRunner::sort_objects() {
    if (auto carried = co_await finish_carried(); !carried) co_return carried;
    if (auto ready = co_await cycle_.go_to_measure_pose(); !ready) co_return ready;
    std::optional<std::uint32_t> empty_since;
    for (;;) {
        if (auto safe = co_await safe_point(); !safe) co_return safe;
        if (snapshot_.state == JobState::stopping) co_return Ok{};
        if (done_counting()) {
            completed_ = "sorted " + std::to_string(snapshot_.sorted()) + " objects";
            co_return Ok{};
        }
        set_phase(JobPhase::measuring);
        auto look = co_await cycle_.look();
        if (!look) co_return look.error();
        if (!look->object) {
            // The board's clock, from the samples themselves: a faster simulator just empties sooner.
            if (!empty_since) empty_since = look->reading.first_ms;
            const auto until = snapshot_.params.until_empty_s;
            if (until && look->reading.last_ms - *empty_since >= *until * 1000) {
                completed_ = "the sorting area stayed empty for " + std::to_string(*until).substr(0, 5) + " s";
                co_return Ok{};
            }
            continue;
        }
        empty_since.reset();
        const ObjectReading& object = *look->object;
        if (!object.flagged.empty()) {
            if (auto saved = record(object, "sorting_area", store::Outcome::flagged, look->reading.first_ms); !saved)
                co_return saved.error();
            co_return make_error("ambiguous_reading", object.flagged + "; the object is left on the area");
        }
        auto sorted = co_await sort_one(object, look->reading.first_ms);
        if (!sorted) co_return sorted.error();
    }
}

awaitable<Result<bool>> JobRunner::sort_one(const ObjectReading& object, std::uint32_t started_ms) {
    auto destination = destinations_.next(object.height_class);
    if (!destination) co_return destination.error();
    if (auto carry = store_.begin_carry(row_of(object, "", store::Outcome::placed, started_ms)); !carry)
        co_return carry.error();
    set_phase(JobPhase::picking);
    if (auto picked = co_await cycle_.pick(object); !picked) co_return picked.error();
    set_phase(JobPhase::verifying);
    auto cleared = co_await cycle_.area_cleared();
    if (!cleared) co_return cleared.error();
    if (!*cleared) {
        // The jaws closed on nothing: recorded, never counted as sorted; the next look retries.
        const auto row = row_of(object, "sorting_area", store::Outcome::dropped, started_ms);
        auto id = store_.end_carry_with(row);
        if (!id) co_return id.error();
        published(row, *id);
        if (++failed_grasps_ >= ctx_.config.settings.grasp_attempts)
            co_return make_error("grasp_failed", "the object is still on the sorting area after " +
                                                     std::to_string(failed_grasps_) + " picks");
        co_return false;
    }
    failed_grasps_ = 0;
    if (auto carrying = store_.mark_carrying(); !carrying) co_return carrying.error();
    set_phase(JobPhase::placing);
    auto id = co_await place(*destination, row_of(object, destination->name, store::Outcome::placed, started_ms));
    if (!id) co_return id.error();
    set_phase(JobPhase::returning);
    if (auto back = co_await cycle_.return_to_measure_pose(); !back) co_return back.error();
    const double cycle_time_s = seconds_since(started_ms);
    if (auto timed = store_.set_cycle_time(*id, cycle_time_s); !timed) co_return timed.error();
    events_.cycle({.job_id = snapshot_.id, .object_id = *id, .cycle_time_s = cycle_time_s});
    co_return true;
}

// Recorded at the release point with the jaws still closed, in the transaction that marks the
// carry releasing: a job cut off before it leaves the object held and unrecorded, one cut off
// after it leaves a record that says to open the jaws there (job_recovery.cpp).
awaitable<Result<std::int64_t>> JobRunner::place(const Destination& destination, store::SortedObject row) {
    if (auto lowered = co_await cycle_.lower(destination, row.height_m); !lowered) co_return lowered.error();
    destinations_.fill(row.height_class);
    row.time = store::timestamp_now();
    auto id = store_.record_release(row, release_joints(cycle_.arm_state()));
    if (!id) co_return id.error();
    published(row, *id);
    if (auto released = co_await cycle_.let_go(destination, row.height_m); !released) co_return released.error();
    if (auto ended = store_.end_carry(); !ended) co_return ended.error();
    co_return *id;
}

double JobRunner::seconds_since(std::uint32_t started_ms) const {
    return static_cast<double>(ctx_.device.state().board_time_ms - started_ms) / 1000.0;
}

store::SortedObject JobRunner::row_of(const ObjectReading& object, const std::string& destination,
                                      store::Outcome outcome, std::uint32_t started_ms) const {
    store::SortedObject row;
    row.job_id = snapshot_.id;
    row.time = store::timestamp_now();
    row.mode = to_int(snapshot_.params.mode);
    row.raw_samples = object.reading.raw;
    row.distance_m = object.distance_m;
    row.height_m = object.height_m;
    row.height_class = object.flagged.empty() ? object.height_class : store::HeightClass::unknown;
    row.confidence = object.reading.confidence;
    row.destination = destination;
    row.cycle_time_s = seconds_since(started_ms);
    row.outcome = outcome;
    return row;
}

Result<std::int64_t> JobRunner::record(const ObjectReading& object, const std::string& destination, store::Outcome outcome,
                         std::uint32_t started_ms) {
    const auto row = row_of(object, destination, outcome, started_ms);
    auto id = store_.record_object(row);
    if (!id) return id.error();
    published(row, *id);
    return *id;
}

void JobRunner::published(store::SortedObject row, std::int64_t id) {
    row.id = id;
    if (auto job = store_.get_job(snapshot_.id)) snapshot_.counts = job->counts;
    events_.object(row);
    events_.transition(snapshot_);
}

}  // namespace armd::sorting
