#include "programs/step_plan.hpp"

#include <algorithm>

#include "arm/inverse_kinematics.hpp"
#include "common/units.hpp"
#include "motion/cartesian_path.hpp"
#include "motion/joint_move.hpp"

namespace armd::programs {

namespace {

Result<motion::ArmState> target_of(const arm::ArmConfig& arm, const motion::ArmState& from, const Step& step) {
    motion::ArmState target = from;
    if (const auto* move = std::get_if<MoveJoints>(&step.action)) {
        for (int i = 0; i < arm::kJointCount; ++i) {
            const auto& joint = arm.joints[static_cast<std::size_t>(i)];
            if (!joint.limits.contains(move->q[i]))
                return make_error("joint_limit", joint.name + " " + std::to_string(move->q[i] / kDeg) +
                                                     " deg is outside its limits");
        }
        target.q = move->q;
        if (move->gripper_width_m) target.gripper_width_m = *move->gripper_width_m;
    } else if (const auto* pose = std::get_if<MovePose>(&step.action)) {
        auto q = arm::solve_ik(arm, pose->pose, from.q);
        if (!q) return q.error();
        target.q = *q;
    } else if (const auto* gripper = std::get_if<GripperStep>(&step.action)) {
        const auto& cal = arm.gripper.calibration;
        target.gripper_width_m = gripper->action == GripperStep::Action::open    ? cal.open_width_m
                                 : gripper->action == GripperStep::Action::close ? cal.closed_width_m
                                                                                 : gripper->width_m;
    }
    return target;
}

bool any_limp(const motion::ChannelPulses& pulses) {
    return std::any_of(pulses.begin(), pulses.end(), [](int us) { return us == 0; });
}

}  // namespace

Result<motion::MotionModel> model_at_speed(const motion::MotionModel& base, double fraction) {
    auto settings = base.settings;
    settings.speed_margin *= fraction;
    return motion::make_motion_model(base.arm, settings);
}

bool moves_arm(const Step& step) {
    return std::holds_alternative<MoveJoints>(step.action) || std::holds_alternative<MovePose>(step.action) ||
           std::holds_alternative<GripperStep>(step.action);
}

motion::ArmState with_limp_placed(const arm::ArmConfig& arm, const motion::ChannelPulses& pulses,
                                  const motion::ArmState& from, const motion::ArmState& target) {
    motion::ArmState placed = from;
    for (int i = 0; i < arm::kJointCount; ++i) {
        if (pulses[static_cast<std::size_t>(arm.joints[static_cast<std::size_t>(i)].channel)] == 0) placed.q[i] = target.q[i];
    }
    if (pulses[static_cast<std::size_t>(arm.gripper.channel)] == 0) placed.gripper_width_m = target.gripper_width_m;
    return placed;
}

Result<motion::MotionPlan> plan_step(const motion::MotionModel& model, const motion::ChannelPulses& pulses,
                                     const motion::ArmState& from, const Step& step) {
    const auto* pose = std::get_if<MovePose>(&step.action);
    if (pose && pose->line) {
        if (any_limp(pulses))
            return make_error("position_unknown", "a straight line needs every servo's position: move to joint angles first");
        return motion::plan_straight_line(model, from, pose->pose);
    }
    auto target = target_of(model.arm, from, step);
    if (!target) return target.error();
    auto plan = motion::first_moves(model.arm, pulses, *target);
    if (!plan) return plan.error();
    auto move = motion::plan_joint_move(model, with_limp_placed(model.arm, pulses, from, *target), *target);
    if (!move) return move.error();
    motion::append(*plan, std::move(*move));
    return plan;
}

}  // namespace armd::programs
