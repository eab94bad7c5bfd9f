#pragma once
// A sorting job as the outside sees it: its parameters, where its state machine stands, and what
// it has done so far. Every change of state or phase is published as a new snapshot.
//
//   running ──pause──▶ pausing ──(safe point)──▶ paused ──resume──▶ running
//      │ stop (also from pausing/paused) ──▶ stopping ──(object done)──▶ stopped
//      │ count reached / area empty long enough ──▶ completed
//      │ abort, emergency stop ──▶ aborted        a device, sensor or area fault ──▶ error
//      │ link lost, board reset ──▶ interrupted
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.hpp"
#include "sorting/sort_mode.hpp"
#include "store/records.hpp"

namespace armd::sorting {

struct JobParams {
    SortMode mode = SortMode::bucket;
    std::optional<int> count;               // sort this many objects, then complete
    std::optional<double> until_empty_s;    // complete once the area stays empty this long (board clock)
};

// Error code "invalid_parameters": count < 1, a negative or non-finite time.
Status validate(const JobParams& params);
// As stored with the job: {"mode":2,"count":50} or {"mode":1,"until_empty_s":5}.
std::string to_json(const JobParams& params);

// interrupted: the link went down or the board reset under the job; the arm's state is no longer
// known, so nothing resumes by itself.
enum class JobState { running, pausing, paused, stopping, completed, stopped, aborted, error, interrupted };
enum class JobPhase { starting, measuring, picking, verifying, placing, returning, idle };

// The operator's controls of a running job (or program run) and the state each leads to:
// pause → pausing, resume → running, stop → stopping. Error code "invalid_transition" from a
// state that does not allow it; `what` names the thing controlled in its message.
enum class JobControl { pause, resume, stop };
Result<JobState> after_control(JobState from, JobControl control, std::string_view what);

std::string_view to_string(JobState state);
std::string_view to_string(JobPhase phase);
bool is_final(JobState state);
// The store's status for a final state.
store::JobStatus job_status(JobState state);

struct JobSnapshot {
    std::int64_t id = 0;
    JobParams params;
    JobState state = JobState::running;
    JobPhase phase = JobPhase::starting;
    store::JobCounts counts;        // placed per class, flagged, dropped
    std::string message;            // why it ended, for people; empty while it runs
    store::Timestamp started_at;
    std::optional<store::Timestamp> ended_at;

    std::int64_t sorted() const { return counts.short_placed + counts.tall_placed; }
};

}  // namespace armd::sorting
