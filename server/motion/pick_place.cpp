#include "motion/pick_place.hpp"

#include <numbers>
#include <optional>
#include <string>

#include "arm/inverse_kinematics.hpp"
#include "motion/cartesian_path.hpp"
#include "motion/joint_move.hpp"

namespace armd::motion {

namespace {

constexpr double kStraightDown_rad = -std::numbers::pi / 2.0;

arm::Pose gripper_down(const Eigen::Vector3d& position_m, double roll_rad) {
    return arm::Pose{position_m, kStraightDown_rad, roll_rad};
}

Error invalid_target(const std::string& why) { return make_error("invalid_target", why); }

// Builds a plan leg by leg. The first refused leg becomes the result, later legs are skipped,
// and nothing partial escapes.
class PlanBuilder {
public:
    PlanBuilder(const MotionModel& model, const ArmState& from)
        : model_(model), plan_(hold_at(from)) {}

    PlanBuilder& joint_move_to(const char* leg, const arm::Pose& pose, double gripper_width_m) {
        if (error_) return *this;
        const auto q = arm::solve_ik(model_.arm, pose, plan_.end.q);
        if (!q.ok()) return fail(leg, q.error());
        return add(leg, plan_joint_move(model_, plan_.end, ArmState{q.value(), gripper_width_m}));
    }

    PlanBuilder& line_to(const char* leg, const arm::Pose& pose) {
        if (error_) return *this;
        return add(leg, plan_straight_line(model_, plan_.end, pose));
    }

    PlanBuilder& gripper_to(const char* leg, double width_m) {
        if (error_) return *this;
        return add(leg, plan_joint_move(model_, plan_.end, ArmState{plan_.end.q, width_m}));
    }

    Result<MotionPlan> result() && {
        if (error_) return *error_;
        return std::move(plan_);
    }

private:
    PlanBuilder& add(const char* leg, Result<MotionPlan> next) {
        if (!next.ok()) return fail(leg, next.error());
        append(plan_, std::move(next.value()));
        return *this;
    }

    PlanBuilder& fail(const char* leg, const Error& e) {
        error_ = make_error(e.code, std::string(leg) + ": " + e.message);
        return *this;
    }

    const MotionModel& model_;
    MotionPlan plan_;
    std::optional<Error> error_;
};

Eigen::Vector3d raised(Eigen::Vector3d p, double dz_m) {
    p.z() += dz_m;
    return p;
}

arm::Pose above_release(const PlaceTarget& target) {
    return gripper_down(raised(target.release_m, target.clearance_m), target.roll_rad);
}

}  // namespace

Result<MotionPlan> plan_pick(const MotionModel& model, const ArmState& from,
                             const PickTarget& target) {
    const double surface_z = model.arm.geometry.table_z_m;
    if (target.clearance_m < 0.0) return invalid_target("clearance must be >= 0");
    if (target.grasp_height_m < 0.0 ||
        surface_z + target.grasp_height_m > target.object_top_m.z()) {
        return invalid_target("grasp height must lie between the work surface and the object's top");
    }
    const arm::Pose above = gripper_down(raised(target.object_top_m, target.clearance_m),
                                         target.roll_rad);
    Eigen::Vector3d grasp = target.object_top_m;
    grasp.z() = surface_z + target.grasp_height_m;

    PlanBuilder b(model, from);
    // The jaws open on the way there: they only need to be open before the descent.
    b.joint_move_to("above object", above, model.arm.gripper.calibration.open_width_m)
        .line_to("descent", gripper_down(grasp, target.roll_rad))
        .gripper_to("grasp", target.grip_width_m)
        .line_to("retreat", above);
    return std::move(b).result();
}

Result<MotionPlan> plan_lower(const MotionModel& model, const ArmState& from, const PlaceTarget& target) {
    if (target.clearance_m < 0.0) return invalid_target("clearance must be >= 0");
    PlanBuilder b(model, from);
    b.joint_move_to("above release point", above_release(target), from.gripper_width_m)
        .line_to("descent", gripper_down(target.release_m, target.roll_rad));
    return std::move(b).result();
}

Result<MotionPlan> plan_let_go(const MotionModel& model, const ArmState& from, const PlaceTarget& target) {
    if (target.clearance_m < 0.0) return invalid_target("clearance must be >= 0");
    PlanBuilder b(model, from);
    b.gripper_to("release", target.release_width_m).line_to("retreat", above_release(target));
    return std::move(b).result();
}

Result<MotionPlan> plan_place(const MotionModel& model, const ArmState& from,
                              const PlaceTarget& target) {
    auto plan = plan_lower(model, from, target);
    if (!plan) return plan;
    auto rest = plan_let_go(model, plan->end, target);
    if (!rest) return rest;
    append(*plan, std::move(*rest));
    return plan;
}

}  // namespace armd::motion
