#include "programs/program_check.hpp"

#include <algorithm>

#include "arm/kinematics.hpp"
#include "arm/statics.hpp"
#include "motion/joint_move.hpp"
#include "motion/keep_out_path.hpp"
#include "programs/step_plan.hpp"
#include "sorting/sorting_service.hpp"

namespace armd::programs {

namespace {

// Points drawn per group of a plan: enough for the page to show a joint move's arc.
constexpr int kSamplesPerGroup = 4;

// The arm through the plan's groups, each a straight line in joint space between the pulses
// before and after it (true of every form a guarded plan runs in but the overlapping one, which
// is sampled as if its groups ran in turn).
std::vector<arm::JointVector> joint_path(const arm::ArmConfig& arm, motion::ChannelPulses pulses,
                                         const motion::MotionPlan& plan, const motion::ArmState& from) {
    std::vector<arm::JointVector> path{from.q};
    arm::JointVector before = from.q;
    for (const auto& step : plan.steps) {
        for (const auto& target : step.targets) pulses[static_cast<std::size_t>(target.channel)] = target.pulse_us;
        if (std::find(pulses.begin(), pulses.end(), 0) != pulses.end()) continue;
        const arm::JointVector after = motion::commanded_angles(arm, pulses);
        for (int k = 1; k <= kSamplesPerGroup; ++k)
            path.push_back(before + (after - before) * (static_cast<double>(k) / kSamplesPerGroup));
        before = after;
    }
    return path;
}

// The grip point and the servos' load along the sampled path.
void describe_path(const arm::ArmConfig& arm, const std::vector<arm::JointVector>& path, CheckedStep& out) {
    out.path_m.clear();
    for (const auto& q : path) {
        out.path_m.push_back(arm::grip_frame(arm.geometry, q).translation());
        const auto loads = arm::torque_loads(arm, q, 0.0);
        for (int j = 0; j < arm::kJointCount; ++j) {
            const double share = loads[static_cast<std::size_t>(j)].ratio();
            if (share > out.torque_share) out.torque_share = share, out.torque_joint = j;
        }
    }
}

void commanded(motion::ChannelPulses& pulses, const motion::MotionPlan& plan) {
    for (const auto& step : plan.steps) {
        for (const auto& target : step.targets) pulses[static_cast<std::size_t>(target.channel)] = target.pulse_us;
    }
}

class Checker {
public:
    Checker(const motion::MotionModel& model, const sorting::SortingConfig& config, const CheckStart& start)
        : base_(model), model_(model), config_(config), state_(start.state), pulses_(start.pulses) {
        result_.budget_ma = model.budget_ma;
    }

    ProgramCheck run(std::span<const FlatStep> steps) {
        for (const auto& flat : steps) {
            CheckedStep checked;
            checked.address = flat.address;
            checked.pass = flat.pass;
            checked.kind = std::string(kind_name(*flat.step));
            checked.label = flat.step->label;
            checked.start_s = result_.duration_s;
            auto done = check(*flat.step, checked);
            checked.end = state_;
            result_.duration_s += checked.duration_s;
            result_.peak_ma = std::max(result_.peak_ma, checked.peak_ma);
            if (checked.torque_share > result_.torque_share)
                result_.torque_share = checked.torque_share, result_.torque_joint = checked.torque_joint;
            result_.steps.push_back(std::move(checked));
            if (!done) {
                result_.failure = StepFailure{flat.address, flat.pass, done.error()};
                break;
            }
        }
        return std::move(result_);
    }

private:
    Status check(const Step& step, CheckedStep& out) {
        if (moves_arm(step)) {
            auto plan = plan_step(model_, pulses_, state_, step);
            if (!plan) return plan.error();
            return run_plan(std::move(*plan), out);
        }
        describe_path(model_.arm, {state_.q}, out);
        if (const auto* wait = std::get_if<Wait>(&step.action)) out.duration_s = wait->duration_s;
        if (const auto* wait = std::get_if<WaitIr>(&step.action)) {
            out.duration_s = wait->timeout_s;
            out.exact = false;
        }
        if (const auto* speed = std::get_if<Speed>(&step.action)) {
            auto scaled = model_at_speed(base_, speed->fraction);
            if (!scaled) return scaled.error();
            model_ = std::move(*scaled);
        }
        if (const auto* cycle = std::get_if<SortCycleStep>(&step.action)) return sort_cycle(*cycle, out);
        return Ok{};
    }

    // The cycle goes to its measure pose through the start pose; what it does from there depends
    // on the object, and is planned and checked as it runs. Its poses are checked as a job's are.
    Status sort_cycle(const SortCycleStep& cycle, CheckedStep& out) {
        out.exact = false;
        if (auto clear = sorting::mode_poses_clear(config_, model_.arm.geometry, cycle.mode); !clear) return clear;
        const auto& poses = config_.poses;
        const motion::ArmState start{poses.start.q, poses.start.gripper_width_m};
        auto plan = motion::first_moves(model_.arm, pulses_, start);
        if (!plan) return plan.error();
        motion::ArmState from = with_limp_placed(model_.arm, pulses_, state_, start);
        for (const auto* pose : {&poses.start, &poses.measure}) {
            const motion::ArmState to{pose->q, pose->gripper_width_m};
            auto leg = motion::plan_joint_move(model_, from, to);
            if (!leg) return leg.error();
            motion::append(*plan, std::move(*leg));
            from = to;
        }
        plan->end = from;
        return run_plan(std::move(*plan), out);
    }

    Status run_plan(motion::MotionPlan plan, CheckedStep& out) {
        // A limp servo's first move goes at once from where nobody knows: no time can be planned.
        if (std::find(pulses_.begin(), pulses_.end(), 0) != pulses_.end()) out.exact = false;
        auto safe = motion::guard_plan(model_.arm, config_.keep_out, pulses_, std::move(plan));
        if (!safe) return safe.error();
        out.duration_s = safe->duration_s();
        out.peak_ma = motion::peak_draw_ma(model_, *safe);
        describe_path(model_.arm, joint_path(model_.arm, pulses_, *safe, state_), out);
        if (out.peak_ma > model_.budget_ma)
            return make_error("over_budget", "the servos moving together draw " + std::to_string(out.peak_ma) +
                                                 " mA, over the supply's " + std::to_string(model_.budget_ma) + " mA");
        commanded(pulses_, *safe);
        state_ = safe->end;
        return Ok{};
    }

    const motion::MotionModel& base_;
    motion::MotionModel model_;
    const sorting::SortingConfig& config_;
    motion::ArmState state_;
    motion::ChannelPulses pulses_;
    ProgramCheck result_;
};

}  // namespace

ProgramCheck check_program(const motion::MotionModel& model, const sorting::SortingConfig& config,
                           const CheckStart& start, std::span<const FlatStep> steps) {
    return Checker(model, config, start).run(steps);
}

}  // namespace armd::programs
