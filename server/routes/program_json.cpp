#include "routes/program_json.hpp"

#include "common/time_text.hpp"
#include "common/units.hpp"
#include "arm/joint.hpp"

#include <algorithm>
#include <cmath>

namespace armd::routes {

using nlohmann::json;

namespace {

json optional_time(const std::optional<store::Timestamp>& t) { return t ? json(iso_text(*t)) : json(nullptr); }

json millimetres(const Eigen::Vector3d& p) {
    return json::array({std::round(p.x() * 1e4) / 10, std::round(p.y() * 1e4) / 10, std::round(p.z() * 1e4) / 10});
}

std::int64_t step_count(const std::string& steps_json) {
    const auto steps = json::parse(steps_json, nullptr, false);
    return steps.is_array() ? static_cast<std::int64_t>(steps.size()) : 0;
}

std::string joint_name(int joint) { return std::string(arm::kJointNames[static_cast<std::size_t>(joint)]); }

json checked_step_json(const programs::CheckedStep& s) {
    json path = json::array();
    for (const auto& p : s.path_m) path.push_back(millimetres(p));
    json angles = json::array();
    for (int i = 0; i < arm::kJointCount; ++i) angles.push_back(s.end.q[i] / kDeg);
    json out = {{"step", s.address}, {"pass", s.pass}, {"kind", s.kind}, {"start_s", s.start_s},
                {"duration_s", s.duration_s}, {"exact", s.exact}, {"peak_ma", s.peak_ma},
                {"torque_share", s.torque_share}, {"torque_joint", joint_name(s.torque_joint)}, {"path_mm", path},
                {"end_angles_deg", angles}, {"end_gripper_mm", s.end.gripper_width_m * 1000}};
    if (!s.label.empty()) out["label"] = s.label;
    return out;
}

json failure_json(const programs::StepFailure& f) {
    json out = {{"step", f.address}, {"pass", f.pass}, {"code", f.error.code}, {"message", f.error.message}};
    for (const auto& [name, value] : f.error.context) out[name] = value;
    return out;
}

}  // namespace

json program_version_json(const store::ProgramVersion& v) {
    return {{"name", v.name}, {"description", v.description}, {"version", v.version},
            {"saved_at", iso_text(v.saved_at)}, {"steps", json::parse(v.steps_json)}};
}

json program_summary_json(const store::ProgramVersion& v) {
    return {{"name", v.name}, {"description", v.description}, {"version", v.version},
            {"saved_at", iso_text(v.saved_at)}, {"step_count", step_count(v.steps_json)}};
}

json program_check_json(const programs::ProgramCheck& check) {
    json steps = json::array();
    for (const auto& s : check.steps) steps.push_back(checked_step_json(s));
    return {{"ok", !check.failure}, {"duration_s", check.duration_s}, {"peak_ma", check.peak_ma},
            {"budget_ma", check.budget_ma}, {"torque_share", check.torque_share},
            {"torque_joint", joint_name(check.torque_joint)}, {"steps", steps},
            {"failure", check.failure ? failure_json(*check.failure) : json(nullptr)}};
}

json program_run_json(const programs::RunSnapshot& run) {
    return {{"id", run.id}, {"program", run.program}, {"version", run.version}, {"state", sorting::to_string(run.state)},
            {"step_mode", run.step_mode}, {"step", run.step ? json(*run.step) : json(nullptr)}, {"pass", run.pass},
            {"steps_done", run.steps_done}, {"steps_total", run.steps_total}, {"message", run.message},
            {"started_at", iso_text(run.started_at)}, {"ended_at", optional_time(run.ended_at)}};
}

json run_step_json(const store::ProgramRunStep& s) {
    return {{"step", s.step}, {"pass", json::parse(s.pass_json)}, {"kind", s.kind},
            {"started_at", iso_text(s.started_at)}, {"ended_at", optional_time(s.ended_at)},
            {"outcome", s.outcome ? json(*s.outcome) : json(nullptr)}, {"message", s.message},
            {"job_id", s.job_id ? json(*s.job_id) : json(nullptr)}};
}

json stored_run_json(const store::ProgramRunRecord& run, bool with_steps) {
    const std::int64_t done = static_cast<std::int64_t>(
        std::count_if(run.steps.begin(), run.steps.end(), [](const auto& s) { return s.outcome == "done"; }));
    json out = {{"id", run.id}, {"program", run.program}, {"version", run.version},
                {"state", store::to_string(run.status)}, {"step_mode", run.step_mode},
                {"step", run.steps.empty() ? json(nullptr) : json(run.steps.back().step)},
                {"pass", run.steps.empty() ? json::array() : json::parse(run.steps.back().pass_json)},
                {"steps_done", done}, {"steps_total", run.steps_total}, {"message", run.message},
                {"started_at", iso_text(run.started_at)}, {"ended_at", optional_time(run.ended_at)}};
    if (with_steps) {
        json steps = json::array();
        for (const auto& s : run.steps) steps.push_back(run_step_json(s));
        out["steps"] = steps;
    }
    return out;
}

json step_event_json(const programs::StepEvent& e) {
    json out = {{"run_id", e.run_id}, {"step", e.step.step}, {"pass", json::parse(e.step.pass_json)},
                {"kind", e.step.kind}, {"event", e.start ? "start" : "end"},
                {"at", iso_text(e.start ? e.step.started_at : e.step.ended_at.value_or(e.step.started_at))}};
    if (!e.start) {
        out["outcome"] = e.step.outcome.value_or("done");
        out["message"] = e.step.message;
    }
    return out;
}

}  // namespace armd::routes
