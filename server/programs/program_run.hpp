#pragma once
// One run of a program, from its first step to its end, under the arm's claim for its whole life,
// with the job's state machine (sorting/job.hpp): pause and stop take effect between steps, an
// abort or an emergency stop at once; in step mode the run pauses before every step. Each step's
// start and end are published and recorded with the run.
#include <boost/asio/awaitable.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "programs/program.hpp"
#include "sorting/job.hpp"
#include "sorting/job_runner.hpp"
#include "sorting/sort_cycle.hpp"
#include "store/store.hpp"

namespace armd::programs {

struct RunSnapshot {
    std::int64_t id = 0;
    std::string program;
    std::int64_t version = 0;
    bool step_mode = false;
    sorting::JobState state = sorting::JobState::running;
    std::optional<std::string> step;   // the step running or next, once the run has begun
    std::vector<int> pass;
    std::int64_t steps_done = 0;
    std::int64_t steps_total = 0;
    std::string message;
    store::Timestamp started_at;
    std::optional<store::Timestamp> ended_at;
};

struct StepEvent {
    std::int64_t run_id = 0;
    store::ProgramRunStep step;   // ended_at and outcome set at its end
    bool start = true;
};

struct RunEvents {
    std::function<void(const RunSnapshot&)> transition;
    std::function<void(const StepEvent&)> step;
    sorting::JobEvents sort_job;   // a sort cycle's job, published as the sorting service's
};

class ProgramRun {
public:
    ProgramRun(sorting::SortContext context, store::Store& store, Program program, RunSnapshot snapshot,
               RunEvents events);

    boost::asio::awaitable<void> run();

    // Error code "invalid_transition" when the state does not allow it.
    Status pause() { return control(sorting::JobControl::pause); }
    Status resume() { return control(sorting::JobControl::resume); }
    Status stop() { return control(sorting::JobControl::stop); }
    void abort(Error why);

    const RunSnapshot& snapshot() const { return snapshot_; }

private:
    Status control(sorting::JobControl control);
    boost::asio::awaitable<Status> run_steps();
    boost::asio::awaitable<Status> safe_point();
    boost::asio::awaitable<Status> execute(const Step& step, store::ProgramRunStep& record);
    boost::asio::awaitable<Status> wait(double seconds);
    boost::asio::awaitable<Status> wait_ir(const WaitIr& wait);
    boost::asio::awaitable<Status> sort_cycle(const SortCycleStep& cycle, store::ProgramRunStep& record);
    void begin(const FlatStep& flat, store::ProgramRunStep& record);
    void end(store::ProgramRunStep& record, const Status& outcome);
    void set_state(sorting::JobState state);
    void finish(sorting::JobState state, std::string message);

    sorting::SortContext ctx_;
    store::Store& store_;
    Program program_;
    RunSnapshot snapshot_;
    RunEvents events_;
    motion::MotionModel model_;   // at the speed the latest speed step set
    bool step_granted_ = false;   // step mode: the resume that lets the next step run
};

}  // namespace armd::programs
