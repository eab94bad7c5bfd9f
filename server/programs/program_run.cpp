#include "programs/program_run.hpp"

#include <nlohmann/json.hpp>

#include "common/log.hpp"
#include "device/command_error.hpp"
#include "programs/step_plan.hpp"
#include "sorting/plan_runner.hpp"
#include "sorting/sensor_reading.hpp"

namespace armd::programs {

namespace {

using boost::asio::awaitable;
using sorting::JobState;


JobState final_state(const Error& e) {
    if (e.code == device::errors::link_down || e.code == device::errors::board_reset) return JobState::interrupted;
    return JobState::error;
}

std::chrono::steady_clock::time_point seconds_from_now(double seconds) {
    return std::chrono::steady_clock::now() +
           std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

std::string pass_text(const std::vector<int>& pass) { return nlohmann::json(pass).dump(); }

}  // namespace

ProgramRun::ProgramRun(sorting::SortContext context, store::Store& store, Program program, RunSnapshot snapshot,
                       RunEvents events)
    : ctx_(context),
      store_(store),
      program_(std::move(program)),
      snapshot_(std::move(snapshot)),
      events_(std::move(events)),
      model_(context.model) {}

Status ProgramRun::control(sorting::JobControl control) {
    const auto next = sorting::after_control(snapshot_.state, control, "a program run");
    if (!next) return next.error();
    // In step mode a resume lets one step through.
    if (control == sorting::JobControl::resume) step_granted_ = snapshot_.step_mode;
    set_state(*next);
    if (control != sorting::JobControl::pause) ctx_.claim.token.notify();
    return Ok{};
}

void ProgramRun::abort(Error why) { ctx_.claim.token.cancel(std::move(why)); }

void ProgramRun::set_state(JobState state) {
    snapshot_.state = state;
    events_.transition(snapshot_);
}

void ProgramRun::finish(JobState state, std::string message) {
    snapshot_.state = state;
    snapshot_.message = std::move(message);
    snapshot_.ended_at = store::timestamp_now();
    if (auto saved = store::finish_program_run(store_.database(), snapshot_.id, sorting::job_status(state), snapshot_.message,
                                               *snapshot_.ended_at);
        !saved) {
        log::warn("programs.run_finish", {{"run", snapshot_.id}, {"error", saved.error().message}});
    }
    events_.transition(snapshot_);
}

awaitable<void> ProgramRun::run() {
    const Status ended = co_await run_steps();
    if (ctx_.claim.token.cancelled()) {
        finish(JobState::aborted, ctx_.claim.token.cancelled()->message);
    } else if (!ended) {
        finish(final_state(ended.error()), "step " + snapshot_.step.value_or("?") + ": " + ended.error().code + ": " +
                                               ended.error().message);
    } else if (snapshot_.state == JobState::stopping) {
        finish(JobState::stopped, "stopped by request after " + std::to_string(snapshot_.steps_done) + " steps");
    } else {
        finish(JobState::completed, "ran " + std::to_string(snapshot_.steps_done) + " steps");
    }
}

// Between steps: where a pause, a stop and step mode take effect.
awaitable<Status> ProgramRun::safe_point() {
    if (snapshot_.step_mode && !step_granted_ && snapshot_.state == JobState::running) set_state(JobState::paused);
    if (snapshot_.state == JobState::pausing) set_state(JobState::paused);
    while (snapshot_.state == JobState::paused && !ctx_.claim.token.cancelled())
        co_await ctx_.claim.token.wait(std::chrono::steady_clock::time_point::max());
    step_granted_ = false;
    if (ctx_.claim.token.cancelled()) co_return *ctx_.claim.token.cancelled();
    co_return Ok{};
}

awaitable<Status> ProgramRun::run_steps() {
    const auto steps = flatten(program_);
    for (const auto& flat : steps) {
        snapshot_.step = flat.address;
        snapshot_.pass = flat.pass;
        if (auto safe = co_await safe_point(); !safe) co_return safe;
        if (snapshot_.state == JobState::stopping) co_return Ok{};
        store::ProgramRunStep record;
        begin(flat, record);
        const Status done = co_await execute(*flat.step, record);
        end(record, done);
        if (!done) co_return done;
        ++snapshot_.steps_done;
        events_.transition(snapshot_);
    }
    co_return Ok{};
}

void ProgramRun::begin(const FlatStep& flat, store::ProgramRunStep& record) {
    record.seq = snapshot_.steps_done + 1;
    record.step = flat.address;
    record.pass_json = pass_text(flat.pass);
    record.kind = std::string(kind_name(*flat.step));
    record.started_at = store::timestamp_now();
    if (auto saved = store::begin_run_step(store_.database(), snapshot_.id, record); !saved)
        log::warn("programs.step_record", {{"run", snapshot_.id}, {"error", saved.error().message}});
    events_.transition(snapshot_);
    events_.step({snapshot_.id, record, true});
}

void ProgramRun::end(store::ProgramRunStep& record, const Status& outcome) {
    record.ended_at = store::timestamp_now();
    record.outcome = outcome ? "done" : ctx_.claim.token.cancelled() ? "cancelled" : "failed";
    if (!outcome) record.message = outcome.error().code + ": " + outcome.error().message;
    if (auto saved = store::end_run_step(store_.database(), snapshot_.id, record); !saved)
        log::warn("programs.step_record", {{"run", snapshot_.id}, {"error", saved.error().message}});
    events_.step({snapshot_.id, record, false});
}

awaitable<Status> ProgramRun::execute(const Step& step, store::ProgramRunStep& record) {
    if (moves_arm(step)) {
        if (auto fault = sorting::device_fault(ctx_.device.state())) co_return *fault;
        const auto& start = ctx_.config.poses.start;
        const auto from = ctx_.motion.known_or({start.q, start.gripper_width_m});
        auto plan = plan_step(model_, ctx_.motion.pulses(), from, step);
        if (!plan) co_return plan.error();
        auto ran = co_await ctx_.motion.run(ctx_.claim, *plan);
        if (!ran) co_return ran.error();
        co_return Ok{};
    }
    if (const auto* w = std::get_if<Wait>(&step.action)) co_return co_await wait(w->duration_s);
    if (const auto* w = std::get_if<WaitIr>(&step.action)) co_return co_await wait_ir(*w);
    if (const auto* cycle = std::get_if<SortCycleStep>(&step.action)) co_return co_await sort_cycle(*cycle, record);
    if (const auto* speed = std::get_if<Speed>(&step.action)) {
        auto scaled = model_at_speed(ctx_.model, speed->fraction);
        if (!scaled) co_return scaled.error();
        model_ = std::move(*scaled);
    }
    co_return Ok{};
}

awaitable<Status> ProgramRun::wait(double seconds) {
    const auto until = seconds_from_now(seconds);
    while (std::chrono::steady_clock::now() < until) {
        if (ctx_.claim.token.cancelled()) co_return *ctx_.claim.token.cancelled();
        co_await ctx_.claim.token.wait(until);
    }
    if (ctx_.claim.token.cancelled()) co_return *ctx_.claim.token.cancelled();
    co_return Ok{};
}

// Readings as a sort takes them (the arm still, noisy ones retried), until one is on the asked
// side of the distance.
awaitable<Status> ProgramRun::wait_ir(const WaitIr& w) {
    const auto until = seconds_from_now(w.timeout_s);
    double last_m = 0;
    while (std::chrono::steady_clock::now() < until) {
        auto reading = co_await sorting::take_reading(ctx_.device, ctx_.claim.token, ctx_.sensor,
                                                      ctx_.config.settings.measurement);
        if (!reading) co_return reading.error();
        last_m = reading->distance.distance_m;
        if (w.below ? last_m < w.distance_m : last_m > w.distance_m) co_return Ok{};
    }
    co_return make_error("ir_timeout", "the IR reading stayed at " + std::to_string(static_cast<int>(last_m * 1000)) +
                                           " mm, not " + (w.below ? "below " : "above ") +
                                           std::to_string(static_cast<int>(w.distance_m * 1000)) + " mm, for " +
                                           nlohmann::json(w.timeout_s).dump() + " s");
}

// One object sorted by the mode, as a job of its own (count 1) under this run's claim: its row,
// carry record and classification are a sort job's.
awaitable<Status> ProgramRun::sort_cycle(const SortCycleStep& cycle, store::ProgramRunStep& record) {
    sorting::JobParams params{cycle.mode, 1, cycle.until_empty_s};
    auto job = store_.create_job(sorting::to_int(cycle.mode), sorting::to_json(params), store::timestamp_now());
    if (!job) co_return job.error();
    record.job_id = job->id;
    sorting::JobSnapshot snapshot;
    snapshot.id = job->id;
    snapshot.params = params;
    snapshot.started_at = job->started_at;
    sorting::JobRunner runner(ctx_, store_, snapshot, events_.sort_job);
    events_.sort_job.transition(runner.snapshot());
    co_await runner.run();
    const auto& ended = runner.snapshot();
    if (ctx_.claim.token.cancelled()) co_return *ctx_.claim.token.cancelled();
    if (ended.state == JobState::completed) co_return Ok{};
    co_return make_error(ended.state == JobState::interrupted ? device::errors::link_down : "sort_cycle_failed",
                         "job " + std::to_string(ended.id) + " ended " + std::string(to_string(ended.state)) + ": " +
                             ended.message);
}

}  // namespace armd::programs
