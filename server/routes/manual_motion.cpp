#include "routes/manual_motion.hpp"

#include <cmath>
#include <vector>

#include "arm/servo_calibration.hpp"
#include "motion/channel_pulses.hpp"
#include "motion/joint_move.hpp"
#include "sorting/plan_runner.hpp"

namespace armd::routes {

using boost::asio::awaitable;

namespace {

// The limp channels, each sent to its target alone and in turn: nothing is known of where they
// are, so no budget can be planned for two of them at once.
motion::MotionPlan first_moves(const motion::ChannelPulses& targets, const device::DeviceState& s) {
    motion::MotionPlan plan;
    int previous = -1;
    for (int ch = 0; ch < arm::kChannelCount; ++ch) {
        if (s.pulses_us[static_cast<std::size_t>(ch)] != 0) continue;
        motion::MotionStep step;
        step.targets.push_back({ch, targets[static_cast<std::size_t>(ch)], 0});
        if (previous >= 0) step.after.set(static_cast<std::size_t>(previous));
        plan.steps.push_back(step);
        previous = ch;
    }
    return plan;
}

// The current state with every unknown joint taken as already at its target.
motion::ArmState known_or_target(const device::DeviceState& s, const motion::ArmState& target) {
    motion::ArmState from = target;
    for (int i = 0; i < arm::kJointCount; ++i) {
        if (const auto& q = s.joint_rad[static_cast<std::size_t>(i)]) from.q[i] = *q;
    }
    if (s.gripper_width_m) from.gripper_width_m = *s.gripper_width_m;
    return from;
}

}  // namespace

ManualMotion::ManualMotion(Domain& domain) : d_(domain), deadman_(domain.executor) {}

Result<motion::ArmState> ManualMotion::current() const {
    const auto& s = d_.device->state();
    motion::ArmState state;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& q = s.joint_rad[static_cast<std::size_t>(i)];
        if (!q) {
            return make_error("position_unknown", "the " + d_.arm.joints[static_cast<std::size_t>(i)].name +
                                                      " servo is limp: move to joint angles or a pose first");
        }
        state.q[i] = *q;
    }
    if (!s.gripper_width_m) return make_error("position_unknown", "the gripper servo is limp");
    state.gripper_width_m = *s.gripper_width_m;
    return state;
}

Status ManualMotion::may_move() const {
    if (d_.sorting->busy()) return make_error("job_running", "a job is in progress (a paused one too: its moves are planned from where it left the arm); stop it first");
    if (signal_ || continuous_) return make_error("motion_running", "another manual move is running");
    if (auto fault = sorting::device_fault(d_.device->state())) return *fault;
    return Ok{};
}

awaitable<Status> ManualMotion::move_to(motion::ArmState target) {
    if (auto allowed = may_move(); !allowed) co_return allowed;
    const auto targets = motion::channel_pulses(d_.arm, target);
    if (!targets) co_return targets.error();
    const auto& s = d_.device->state();
    auto plan = first_moves(*targets, s);
    auto joint_move = motion::plan_joint_move(d_.motion, known_or_target(s, target), target);
    if (!joint_move) co_return joint_move.error();
    motion::append(plan, std::move(*joint_move));
    co_return co_await run(std::move(plan));
}

awaitable<Status> ManualMotion::run(motion::MotionPlan plan) {
    if (auto allowed = may_move(); !allowed) co_return allowed;
    auto signal = std::make_shared<sorting::JobSignal>(d_.executor);
    signal_ = signal;
    auto done = co_await sorting::run_plan(*d_.device, *signal, plan);
    if (signal_ == signal) signal_.reset();
    if (!done) co_return done.error();
    co_return Ok{};
}

awaitable<Status> ManualMotion::move_gripper(double width_m) {
    if (auto state = current()) {
        state->gripper_width_m = width_m;
        co_return co_await move_to(*state);
    }
    const auto pulse = arm::pulse_for_width(d_.arm.gripper.calibration, width_m);
    if (!pulse) co_return pulse.error();
    const int channel = d_.arm.gripper.channel;
    motion::MotionStep step;
    step.targets.push_back(
        {channel, static_cast<int>(std::lround(*pulse)), d_.motion.channels[static_cast<std::size_t>(channel)].speed_us_per_s});
    motion::MotionPlan plan;
    plan.steps.push_back(step);
    co_return co_await run(std::move(plan));
}

void ManualMotion::abort(const Error& why) {
    if (signal_) signal_->abort(why);
    signal_.reset();
    continuous_ = false;
    deadman_.cancel();
}

awaitable<Status> ManualMotion::stop() {
    abort(make_error("aborted", "stopped by the operator"));
    auto held = co_await d_.device->hold();
    if (!held) co_return held.error();
    co_return Ok{};
}

}  // namespace armd::routes
