#include "programs/program_service.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>

#include "common/log.hpp"
#include "sorting/plan_runner.hpp"

namespace armd::programs {

namespace {

using boost::asio::awaitable;

awaitable<void> run_program(std::shared_ptr<ProgramRun> run, std::shared_ptr<sorting::MotionClaim> claim) {
    co_await run->run();
    (void)claim;
}

Error no_run() { return make_error("no_run", "no program is running"); }

// The check's failure as the run's refusal: its code, the step named beside the message.
Error refused(const StepFailure& failure) {
    Error e = failure.error;
    e.message = "step " + failure.address + ": " + e.message;
    e.context.emplace_back("step", failure.address);
    return e;
}

// A stored version as the program it holds.
Result<Program> parsed(const store::ProgramVersion& saved) {
    const nlohmann::json document = {{"description", saved.description},
                                     {"steps", nlohmann::json::parse(saved.steps_json)}};
    return parse_program(document, saved.name);
}

}  // namespace

ProgramService::ProgramService(boost::asio::any_io_executor executor, sorting::SortingService& sorting)
    : executor_(std::move(executor)), sorting_(sorting) {}

ProgramService::~ProgramService() {
    if (run_) run_->abort(make_error("interrupted", "the service shut down"));
}

Result<store::ProgramVersion> ProgramService::save(std::string_view name, const nlohmann::json& document) {
    auto program = parse_program(document, name);
    if (!program) return program.error();
    return store::save_program(store().database(), name, program->description, steps_json(program->steps).dump(),
                               store::timestamp_now());
}

ProgramCheck ProgramService::check(const Program& program) const {
    const auto& start = sorting_.config().poses.start;
    auto& motion = sorting_.motion();
    const CheckStart from{motion.known_or({start.q, start.gripper_width_m}), motion.pulses()};
    const auto steps = flatten(program);
    return check_program(sorting_.model(), sorting_.config(), from, steps);
}

Result<RunSnapshot> ProgramService::start(std::string_view name, std::optional<std::int64_t> version, bool step_mode) {
    auto saved = store::get_program(store().database(), name, version);
    if (!saved) return saved.error();
    auto program = parsed(*saved);
    if (!program) return program.error();
    if (run_) return make_error("job_running", "program run " + std::to_string(run_->snapshot().id) + " is running");
    if (const auto checked = check(*program); checked.failure) return refused(*checked.failure);
    if (auto fault = sorting::device_fault(sorting_.device().state())) return *fault;
    auto claim = sorting_.motion().claim_for_job();
    if (!claim) return claim.error();
    RunSnapshot snapshot;
    snapshot.program = program->name;
    snapshot.version = saved->version;
    snapshot.step_mode = step_mode;
    snapshot.steps_total = static_cast<std::int64_t>(flatten(*program).size());
    snapshot.started_at = store::timestamp_now();
    store::ProgramRunRecord record;
    record.program = snapshot.program;
    record.version = snapshot.version;
    record.step_mode = step_mode;
    record.steps_total = snapshot.steps_total;
    record.started_at = snapshot.started_at;
    auto id = store::create_program_run(store().database(), record);
    if (!id) return id.error();
    snapshot.id = *id;
    RunEvents events{[this](const RunSnapshot& s) { on_transition(s); },
                     [this](const StepEvent& e) { step_observers_.publish(e); }, sorting_.published_events()};
    sorting::SortContext context{sorting_.device(), sorting_.motion(), **claim, sorting_.model(), sorting_.sensor(),
                                 sorting_.config()};
    // co_spawn may run the program at once, up to its first wait: a program that never waits
    // (speed steps alone) has ended, and run_ been reset, before co_spawn returns.
    auto run = std::make_shared<ProgramRun>(context, store(), std::move(*program), snapshot, std::move(events));
    run_ = run;
    log::info("programs.run_start", {{"run", snapshot.id}, {"program", snapshot.program}, {"version", snapshot.version}});
    run_observers_.publish(run->snapshot());
    boost::asio::co_spawn(executor_, run_program(run, std::move(*claim)), boost::asio::detached);
    return run->snapshot();
}

void ProgramService::on_transition(const RunSnapshot& snapshot) {
    const bool ended = sorting::is_final(snapshot.state);
    if (ended) {
        last_ = snapshot;
        run_.reset();
        log::info("programs.run_end", {{"run", snapshot.id}, {"status", std::string(to_string(snapshot.state))},
                                       {"message", snapshot.message}});
    }
    run_observers_.publish(snapshot);
    if (ended) idle_observers_.publish(snapshot);
}

Result<RunSnapshot> ProgramService::pause() {
    if (!run_) return no_run();
    if (auto done = run_->pause(); !done) return done.error();
    return run_->snapshot();
}

Result<RunSnapshot> ProgramService::resume() {
    if (!run_) return no_run();
    if (auto done = run_->resume(); !done) return done.error();
    return run_->snapshot();
}

Result<RunSnapshot> ProgramService::stop() {
    if (!run_) return no_run();
    if (auto done = run_->stop(); !done) return done.error();
    return run_->snapshot();
}

awaitable<Result<RunSnapshot>> ProgramService::abort() {
    if (!run_) co_return no_run();
    run_->abort(make_error("aborted", "aborted by request"));
    if (auto held = co_await sorting_.device().hold(); !held)
        log::warn("programs.abort_hold", {{"error", held.error().message}});
    sorting::CancelToken idle(executor_);
    auto subscription = idle_observers_.subscribe([&](const RunSnapshot&) { idle.notify(); });
    while (run_) co_await idle.wait(std::chrono::steady_clock::time_point::max());
    co_return *last_;
}

std::optional<RunSnapshot> ProgramService::current() const {
    if (run_) return run_->snapshot();
    return last_;
}

device::Subscription ProgramService::subscribe_runs(std::function<void(const RunSnapshot&)> observer) {
    return run_observers_.subscribe(std::move(observer));
}

device::Subscription ProgramService::subscribe_steps(std::function<void(const StepEvent&)> observer) {
    return step_observers_.subscribe(std::move(observer));
}

}  // namespace armd::programs
