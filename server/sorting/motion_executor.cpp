#include "sorting/motion_executor.hpp"

#include <cmath>

#include "arm/servo_calibration.hpp"
#include "motion/cartesian_path.hpp"
#include "motion/channel_pulses.hpp"
#include "motion/joint_move.hpp"

namespace armd::sorting {

using boost::asio::awaitable;

MotionExecutor::MotionExecutor(boost::asio::any_io_executor executor, device::Device& device,
                               motion::MotionModel model, motion::KeepOut keep_out)
    : executor_(executor),
      device_(device),
      model_(std::move(model)),
      keep_out_(std::move(keep_out)),
      deadman_(executor) {}

Result<std::shared_ptr<MotionClaim>> MotionExecutor::claim(MotionClaim::Holder holder) {
    if (const auto running = current_.lock()) {
        if (running->holder == MotionClaim::Holder::job)
            return make_error("job_running", "a job is in progress (a paused one too: its moves are planned from "
                                             "where it left the arm); stop it first");
        return make_error("motion_running", "another manual move is running");
    }
    auto claimed = std::make_shared<MotionClaim>(holder, executor_);
    current_ = claimed;
    return claimed;
}

Result<std::shared_ptr<MotionClaim>> MotionExecutor::claim_for_job() { return claim(MotionClaim::Holder::job); }

Status MotionExecutor::set_model(motion::MotionModel model) {
    if (auto idle = claim(MotionClaim::Holder::operator_motion); !idle) return idle.error();
    model_ = std::move(model);
    return Ok{};
}

Status MotionExecutor::set_keep_out(motion::KeepOut keep_out) {
    if (auto idle = claim(MotionClaim::Holder::operator_motion); !idle) return idle.error();
    if (auto valid = motion::validate_keep_out(model_.arm.geometry, keep_out); !valid) return valid;
    if (const auto here = current()) {
        if (auto clear = motion::check_pose(model_.arm.geometry, keep_out, here->q); !clear) {
            Error occupied = clear.error();
            occupied.code = "zone_occupied";
            occupied.message = "where the arm stands now, " + occupied.message + ": move it clear first";
            return occupied;
        }
    }
    keep_out_ = std::move(keep_out);
    return Ok{};
}

Result<motion::MotionPlan> MotionExecutor::guarded_to_run(motion::MotionPlan plan) {
    auto safe = motion::guard_plan(model_.arm, keep_out_, pulses(), std::move(plan));
    if (safe && !safe->steps.empty()) planned_peak_ma_ = motion::peak_draw_ma(model_, *safe);
    return safe;
}

motion::ChannelPulses MotionExecutor::pulses() const {
    motion::ChannelPulses now{};
    for (std::size_t ch = 0; ch < now.size(); ++ch) now[ch] = device_.state().pulses_us[ch];
    return now;
}

Result<motion::ArmState> MotionExecutor::current() const {
    const auto& s = device_.state();
    motion::ArmState state;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& q = s.joint_rad[static_cast<std::size_t>(i)];
        if (!q) {
            return make_error("position_unknown", "the " + model_.arm.joints[static_cast<std::size_t>(i)].name +
                                                      " servo is limp: move to joint angles or a pose first");
        }
        state.q[i] = *q;
    }
    if (!s.gripper_width_m) return make_error("position_unknown", "the gripper servo is limp");
    state.gripper_width_m = *s.gripper_width_m;
    return state;
}

motion::ArmState MotionExecutor::known_or(const motion::ArmState& fallback) const {
    const auto& s = device_.state();
    motion::ArmState known = fallback;
    for (int i = 0; i < arm::kJointCount; ++i) {
        if (const auto& q = s.joint_rad[static_cast<std::size_t>(i)]) known.q[i] = *q;
    }
    if (s.gripper_width_m) known.gripper_width_m = *s.gripper_width_m;
    return known;
}

Result<motion::MotionPlan> MotionExecutor::first_moves(const motion::ArmState& target) const {
    return motion::first_moves(model_.arm, pulses(), target);
}

awaitable<Result<PlanReport>> MotionExecutor::run(MotionClaim& claim, const motion::MotionPlan& plan) {
    auto safe = guarded_to_run(plan);
    if (!safe) co_return safe.error();
    co_return co_await run_plan(device_, claim.token, *safe);
}

awaitable<Status> MotionExecutor::run_claimed(std::shared_ptr<MotionClaim> claim, motion::MotionPlan plan) {
    auto safe = guarded_to_run(std::move(plan));
    if (!safe) co_return safe.error();
    auto done = co_await run_plan(device_, claim->token, *safe);
    if (!done) co_return done.error();
    co_return Ok{};
}

awaitable<Status> MotionExecutor::move_to(motion::ArmState target) {
    auto claimed = claim(MotionClaim::Holder::operator_motion);
    if (!claimed) co_return claimed.error();
    if (auto fault = device_fault(device_.state())) co_return *fault;
    auto plan = first_moves(target);
    if (!plan) co_return plan.error();
    auto joint_move = motion::plan_joint_move(model_, known_or(target), target);
    if (!joint_move) co_return joint_move.error();
    motion::append(*plan, std::move(*joint_move));
    co_return co_await run_claimed(std::move(*claimed), std::move(*plan));
}

awaitable<Status> MotionExecutor::run(motion::MotionPlan plan) {
    auto claimed = claim(MotionClaim::Holder::operator_motion);
    if (!claimed) co_return claimed.error();
    if (auto fault = device_fault(device_.state())) co_return *fault;
    co_return co_await run_claimed(std::move(*claimed), std::move(plan));
}

awaitable<Status> MotionExecutor::move_straight(arm::Pose target) {
    const auto from = current();
    if (!from) co_return from.error();
    auto plan = motion::plan_straight_line(model_, *from, target);
    if (!plan) co_return plan.error();
    co_return co_await run(std::move(*plan));
}

awaitable<Status> MotionExecutor::move_gripper(double width_m) {
    if (auto state = current()) {
        state->gripper_width_m = width_m;
        co_return co_await move_to(*state);
    }
    const auto pulse = arm::pulse_for_width(model_.arm.gripper.calibration, width_m);
    if (!pulse) co_return pulse.error();
    const int channel = model_.arm.gripper.channel;
    motion::MotionStep step;
    step.targets.push_back({channel, static_cast<int>(std::lround(*pulse)),
                            model_.channels[static_cast<std::size_t>(channel)].speed_us_per_s});
    motion::MotionPlan plan;
    plan.steps.push_back(step);
    co_return co_await run(std::move(plan));
}

void MotionExecutor::cancel(const Error& why) {
    if (const auto running = current_.lock()) running->token.cancel(why);
    jog_.reset();
    deadman_.cancel();
}

awaitable<Status> MotionExecutor::stop() {
    if (const auto running = current_.lock(); running && running->holder == MotionClaim::Holder::job)
        co_return make_error("job_running", "a job is moving the arm: pause, stop or abort the job instead");
    cancel(make_error("aborted", "stopped by the operator"));
    auto held = co_await device_.hold();
    if (!held) co_return held.error();
    co_return Ok{};
}

}  // namespace armd::sorting
