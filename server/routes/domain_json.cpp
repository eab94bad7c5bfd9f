#include "routes/domain_json.hpp"

#include "routes/domain.hpp"

#include <cmath>

#include "arm/kinematics.hpp"
#include "common/units.hpp"
#include "common/time_text.hpp"

namespace armd::routes {

using nlohmann::json;

namespace {

// Joint angles read back from pulses carry float noise the page would print.
double rounded(double value, double step) { return std::round(value / step) * step; }

json optional_number(const std::optional<double>& value, double scale, double step) {
    return value ? json(rounded(*value * scale, step)) : json(nullptr);
}

std::optional<arm::JointVector> known_joints(const device::DeviceState& state) {
    arm::JointVector q;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& angle = state.joint_rad[static_cast<std::size_t>(i)];
        if (!angle) return std::nullopt;
        q[i] = *angle;
    }
    return q;
}

}  // namespace

json link_json(const device::DeviceState& state, const std::string& url) {
    json link = {{"state", device::to_string(state.link)}, {"url", url}, {"message", state.reason},
                 {"board", device::to_string(state.board)},
                 {"baud", state.baud ? json(state.baud) : json(nullptr)}};
    if (state.banner) {
        link["firmware"] = {{"version", state.banner->firmware_version}, {"protocol", state.banner->protocol},
                            {"reset_cause", state.banner->reset_cause}};
    }
    return link;
}

json device_json(const device::DeviceState& state) {
    const auto& c = state.counters;
    json device = {{"state", device::to_string(state.firmware)},
                   {"estop", state.firmware == device::FirmwareState::estop},
                   {"alarm", state.firmware == device::FirmwareState::alarm},
                   {"moving", state.any_moving()},
                   {"board_time_ms", state.board_time_ms},
                   {"counters",
                    {{"bad_crc", c.bad_crc}, {"timeouts", c.timeouts}, {"firmware_errors", c.firmware_errors},
                     {"resends", c.resends}, {"resets", c.resets}, {"disconnects", c.disconnects}, {"ir_samples", c.ir_samples}}}};
    if (state.last_alarm) device["last_alarm"] = {{"code", state.last_alarm->code}, {"text", state.last_alarm->text}};
    return device;
}

json joints_json(const arm::ArmConfig& arm, const device::DeviceState& state) {
    json joints = json::array();
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& joint = arm.joints[static_cast<std::size_t>(i)];
        const auto channel = static_cast<std::size_t>(joint.channel);
        joints.push_back({{"name", joint.name},
                          {"angle_deg", optional_number(state.joint_rad[static_cast<std::size_t>(i)], 1 / kDeg, 0.01)},
                          {"pulse_us", state.pulses_us[channel]},
                          {"min_deg", rounded(joint.limits.min_rad / kDeg, 0.01)},
                          {"max_deg", rounded(joint.limits.max_rad / kDeg, 0.01)},
                          {"moving", state.moving[channel]}});
    }
    return joints;
}

json gripper_json(const arm::ArmConfig& arm, const device::DeviceState& state) {
    const auto& cal = arm.gripper.calibration;
    const auto channel = static_cast<std::size_t>(arm.gripper.channel);
    return {{"opening_mm", optional_number(state.gripper_width_m, 1000, 0.01)},
            {"pulse_us", state.pulses_us[channel]},
            {"min_mm", cal.closed_width_m * 1000},
            {"max_mm", cal.open_width_m * 1000},
            {"moving", state.moving[channel]}};
}

json pose_json(const arm::ArmConfig& arm, const device::DeviceState& state) {
    const auto q = known_joints(state);
    if (!q) return nullptr;
    const arm::Pose pose = arm::grip_pose(arm.geometry, *q);
    return {{"x_mm", rounded(pose.position_m.x() * 1000, 0.01)},
            {"y_mm", rounded(pose.position_m.y() * 1000, 0.01)},
            {"z_mm", rounded(pose.position_m.z() * 1000, 0.01)},
            {"pitch_deg", rounded(pose.pitch_rad / kDeg, 0.01)},
            {"roll_deg", rounded(pose.roll_rad / kDeg, 0.01)}};
}

json arm_json(const arm::ArmConfig& arm, const device::DeviceState& state) {
    return {{"joints", joints_json(arm, state)}, {"gripper", gripper_json(arm, state)}, {"pose", pose_json(arm, state)}};
}

json ir_json(const device::IrSample& sample) {
    return {{"raw", sample.raw},
            {"volts", rounded(sample.volts, 0.0001)},
            {"distance_mm", rounded(sample.distance.distance_m * 1000, 0.1)},
            {"t_ms", sample.board_time_ms},
            {"ambiguous", sample.distance.range != sensor::Range::in_range},
            {"range", std::string(sensor::to_string(sample.distance.range))}};
}

json supply_json(const motion::MotionModel& model, const device::DeviceState& state, std::optional<int> planned_peak_ma,
                 std::optional<double> measured_ma) {
    int moving_ma = 0;
    for (std::size_t ch = 0; ch < model.channels.size(); ++ch) {
        if (state.moving[ch]) moving_ma += model.channels[ch].current_ma;
    }
    return {{"budget_ma", model.budget_ma},
            {"moving_ma", moving_ma},
            {"planned_peak_ma", planned_peak_ma ? json(*planned_peak_ma) : json(nullptr)},
            // To 10 mA: the simulated servos' draw wavers, and a topic sends only what changed.
            {"measured_ma", measured_ma ? json(std::round(*measured_ma / 10) * 10) : json(nullptr)}};
}

json latest_ir_json(const device::DeviceState& state) {
    const auto latest = state.ir.latest(1);
    return latest.empty() ? json(nullptr) : ir_json(latest.front());
}

json counts_json(const store::JobCounts& counts) {
    return {{"short", counts.short_placed},
            {"tall", counts.tall_placed},
            {"flagged", counts.flagged},
            {"dropped", counts.dropped},
            {"sorted", counts.short_placed + counts.tall_placed}};
}

json job_json(const sorting::JobSnapshot& job) {
    return {{"id", job.id},
            {"mode", sorting::to_int(job.params.mode)},
            {"status", sorting::to_string(job.state)},
            {"step", sorting::to_string(job.phase)},
            {"message", job.message},
            {"count", job.params.count ? json(*job.params.count) : json(nullptr)},
            {"until_empty_s", job.params.until_empty_s ? json(*job.params.until_empty_s) : json(nullptr)},
            {"counts", counts_json(job.counts)},
            {"started_at", iso_text(job.started_at)},
            {"ended_at", job.ended_at ? json(iso_text(*job.ended_at)) : json(nullptr)}};
}

json stored_job_json(const store::Job& job) {
    json parameters = json::parse(job.parameters_json, nullptr, false);
    if (parameters.is_discarded()) parameters = json::object();
    return {{"id", job.id},
            {"mode", job.mode},
            {"status", store::to_string(job.status)},
            {"message", job.message},
            {"count", parameters.value("count", json(nullptr))},
            {"until_empty_s", parameters.value("until_empty_s", json(nullptr))},
            {"parameters", parameters},
            {"counts", counts_json(job.counts)},
            {"started_at", iso_text(job.started_at)},
            {"ended_at", job.ended_at ? json(iso_text(*job.ended_at)) : json(nullptr)}};
}

json object_json(const store::SortedObject& o) {
    return {{"id", o.id},
            {"job_id", o.job_id},
            {"time", iso_text(o.time)},
            {"mode", o.mode},
            {"class", store::to_string(o.height_class)},
            {"height_mm", rounded(o.height_m * 1000, 0.01)},
            {"distance_mm", rounded(o.distance_m * 1000, 0.01)},
            {"confidence", o.confidence},
            {"destination", o.destination},
            {"cycle_ms", std::round(o.cycle_time_s * 1000)},
            {"outcome", store::to_string(o.outcome)},
            {"raw_samples", o.raw_samples}};
}

namespace {

template <typename T>
json time_or_null(const T& t) {
    return t ? json(iso_text(std::chrono::time_point_cast<std::chrono::microseconds>(*t))) : json(nullptr);
}

json error_or_null(const std::optional<Error>& error) {
    return error ? json{{"code", error->code}, {"message", error->message}} : json(nullptr);
}

}  // namespace

json sweep_json(const calibration::SweepStatus& s) {
    json points = json::array();
    for (const auto& p : s.points) points.push_back({{"distance_mm", p.distance_m * 1000}, {"volts", p.volts}});
    return {{"state", calibration::to_string(s.state)},
            {"points", points},
            {"total", s.total},
            {"record", s.saved ? json(calibration::sweep_record_json(*s.saved)) : json(nullptr)},
            {"baseline_mm", s.baseline_m ? json(*s.baseline_m * 1000) : json(nullptr)},
            {"started_at", time_or_null(s.started_at)},
            {"finished_at", time_or_null(s.finished_at)},
            {"error", error_or_null(s.error)}};
}

json flash_json(const flash::FlashStatus& f) {
    return {{"state", flash::to_string(f.state)},
            {"port", f.port},
            {"phase", flash::to_string(f.progress.phase)},
            {"percent", f.progress.percent},
            {"baud", f.progress.baud ? json(f.progress.baud) : json(nullptr)},
            {"image_version", f.image_version ? json(*f.image_version) : json(nullptr)},
            {"board_version", f.board_version ? json(*f.board_version) : json(nullptr)},
            {"started_at", time_or_null(f.started_at)},
            {"finished_at", time_or_null(f.finished_at)},
            {"avrdude_ms", f.avrdude_duration ? json(f.avrdude_duration->count()) : json(nullptr)},
            {"error", error_or_null(f.error)}};
}

json status_json(const Domain& d, const json& lease) {
    const auto& s = d.device->state();
    const auto job = d.sorting->current_job();
    return {{"link", link_json(s, d.device_url)},
            {"device", device_json(s)},
            {"joints", joints_json(d.arm, s)},
            {"gripper", gripper_json(d.arm, s)},
            {"pose", pose_json(d.arm, s)},
            {"ir", latest_ir_json(s)},
            {"job", job ? job_json(*job) : json(nullptr)},
            {"supply", d.supply()},
            {"lease", lease},
            {"mqtt", d.mqtt_state ? d.mqtt_state() : json(nullptr)}};
}

json Domain::supply() const {
    return supply_json(motion, device->state(), motion_exec->planned_peak_ma(),
                       sim_current_ma ? std::optional<double>(sim_current_ma()) : std::nullopt);
}

}  // namespace armd::routes
