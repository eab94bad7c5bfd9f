#include "sorting/job.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace armd::sorting {

Status validate(const JobParams& params) {
    if (params.count && *params.count < 1) return make_error("invalid_parameters", "count must be at least 1");
    if (params.until_empty_s && (!std::isfinite(*params.until_empty_s) || *params.until_empty_s < 0))
        return make_error("invalid_parameters", "until_empty_s must be a time >= 0");
    return Ok{};
}

std::string to_json(const JobParams& params) {
    nlohmann::ordered_json j{{"mode", to_int(params.mode)}};
    if (params.count) j["count"] = *params.count;
    if (params.until_empty_s) j["until_empty_s"] = *params.until_empty_s;
    return j.dump();
}

std::string_view to_string(JobState state) {
    switch (state) {
        case JobState::running: return "running";
        case JobState::pausing: return "pausing";
        case JobState::paused: return "paused";
        case JobState::stopping: return "stopping";
        case JobState::completed: return "completed";
        case JobState::stopped: return "stopped";
        case JobState::aborted: return "aborted";
        case JobState::error: return "error";
        case JobState::interrupted: return "interrupted";
    }
    return "error";
}

std::string_view to_string(JobPhase phase) {
    switch (phase) {
        case JobPhase::starting: return "starting";
        case JobPhase::measuring: return "measuring";
        case JobPhase::picking: return "picking";
        case JobPhase::verifying: return "verifying";
        case JobPhase::placing: return "placing";
        case JobPhase::returning: return "returning";
        case JobPhase::idle: return "idle";
    }
    return "idle";
}

Result<JobState> after_control(JobState from, JobControl control, std::string_view what) {
    const bool live = from == JobState::running || from == JobState::pausing || from == JobState::paused;
    const bool allowed = control == JobControl::pause    ? from == JobState::running
                         : control == JobControl::resume ? from == JobState::pausing || from == JobState::paused
                                                         : live;
    static constexpr std::string_view kVerbs[] = {"pause", "resume", "stop"};
    if (!allowed)
        return make_error("invalid_transition", "cannot " + std::string(kVerbs[static_cast<int>(control)]) + " " +
                                                    std::string(what) + " that is " + std::string(to_string(from)));
    static constexpr JobState kNext[] = {JobState::pausing, JobState::running, JobState::stopping};
    return kNext[static_cast<int>(control)];
}

bool is_final(JobState state) {
    return state == JobState::completed || state == JobState::stopped || state == JobState::aborted ||
           state == JobState::error || state == JobState::interrupted;
}

store::JobStatus job_status(JobState state) {
    switch (state) {
        case JobState::completed: return store::JobStatus::completed;
        case JobState::stopped: return store::JobStatus::stopped;
        case JobState::aborted: return store::JobStatus::aborted;
        case JobState::error: return store::JobStatus::error;
        case JobState::interrupted: return store::JobStatus::interrupted;
        default: return store::JobStatus::running;
    }
}

}  // namespace armd::sorting
