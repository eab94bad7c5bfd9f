#include "motion/cartesian_path.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "arm/inverse_kinematics.hpp"
#include "arm/kinematics.hpp"
#include "motion/channel_pulses.hpp"
#include "motion/group_timing.hpp"

namespace armd::motion {

namespace {

// Each halving shortens a segment's bow about fourfold; six halve the spacing 64 times over, so
// a segment still off the line after that is not bowing but jumping.
constexpr int kMaxRefinement = 6;

struct Line {
    arm::Pose from;
    arm::Pose to;

    arm::Pose at(double s) const {
        arm::Pose p;
        p.position_m = from.position_m + s * (to.position_m - from.position_m);
        p.pitch_rad = from.pitch_rad + s * (to.pitch_rad - from.pitch_rad);
        p.roll_rad = from.roll_rad + s * arm::wrap_angle(to.roll_rad - from.roll_rad);
        return p;
    }

    double distance_from(const Eigen::Vector3d& p) const {
        const Eigen::Vector3d d = to.position_m - from.position_m;
        const double len2 = d.squaredNorm();
        const double s = len2 > 0.0 ? std::clamp((p - from.position_m).dot(d) / len2, 0.0, 1.0)
                                    : 0.0;
        return (p - (from.position_m + s * d)).norm();
    }
};

struct Waypoint {
    ArmState state;
    ChannelPulses pulses{};
};

std::string mm(const Eigen::Vector3d& p) {
    return "(" + std::to_string(p.x() * 1000.0) + ", " + std::to_string(p.y() * 1000.0) + ", " +
           std::to_string(p.z() * 1000.0) + ") mm";
}

Error at_waypoint(const Error& e, const arm::Pose& pose) {
    return make_error(e.code, "waypoint " + mm(pose.position_m) + ": " + e.message);
}

class LineSampler {
public:
    LineSampler(const MotionModel& model, const Line& line) : model_(model), line_(line) {}

    // Appends the waypoints after s_a up to s_b, refining where the ramps would bow.
    Status sample(double s_a, double s_b, int depth, std::vector<Waypoint>& out) const {
        const Waypoint a = out.back();
        const auto b = waypoint(s_b, a.state);
        if (!b.ok()) return b.error();
        if (!bows_off_line(a, b.value())) {
            out.push_back(b.value());
            return Ok{};
        }
        if (depth == kMaxRefinement) {
            return make_error("path_deviation", "the joints cannot follow the line near " +
                                                    mm(line_.at(s_b).position_m));
        }
        const double s_m = 0.5 * (s_a + s_b);
        if (const Status first = sample(s_a, s_m, depth + 1, out); !first.ok()) return first;
        return sample(s_m, s_b, depth + 1, out);
    }

private:
    Result<Waypoint> waypoint(double s, const ArmState& near) const {
        const arm::Pose pose = line_.at(s);
        const auto q = arm::solve_ik(model_.arm, pose, near.q);
        if (!q.ok()) return at_waypoint(q.error(), pose);
        const ArmState state{q.value(), near.gripper_width_m};
        const auto pulses = channel_pulses(model_.arm, state);
        if (!pulses.ok()) return at_waypoint(pulses.error(), pose);
        return Waypoint{state, pulses.value()};
    }

    // Judged on the whole-microsecond pulses: where the firmware actually puts the joints, at
    // the waypoint and halfway along the ramps to it.
    bool bows_off_line(const Waypoint& a, const Waypoint& b) const {
        const arm::JointVector qa = commanded_angles(model_.arm, a.pulses);
        const arm::JointVector qb = commanded_angles(model_.arm, b.pulses);
        const double tolerance = model_.settings.line_tolerance_m;
        return off_line(qb, tolerance) || off_line(0.5 * (qa + qb), tolerance);
    }

    bool off_line(const arm::JointVector& q, double tolerance) const {
        return line_.distance_from(arm::grip_frame(model_.arm.geometry, q).translation()) >
               tolerance;
    }

    const MotionModel& model_;
    Line line_;
};

Result<std::vector<Waypoint>> sample_line(const MotionModel& model, const ArmState& from,
                                          const Line& line) {
    const double length = (line.to.position_m - line.from.position_m).norm();
    const int segments =
        std::max(1, static_cast<int>(std::ceil(length / model.settings.waypoint_spacing_m)));
    const auto start = channel_pulses(model.arm, from);
    if (!start.ok()) return start.error();
    std::vector<Waypoint> waypoints{{from, start.value()}};
    const LineSampler sampler(model, line);
    for (int i = 1; i <= segments; ++i) {
        const Status s = sampler.sample(double(i - 1) / segments, double(i) / segments, 0,
                                        waypoints);
        if (!s.ok()) return s.error();
    }
    return waypoints;
}

// One synchronised group from a to b, paced by the slowest channel at its speed cap.
Result<MotionStep> group_step(const MotionModel& model, const Waypoint& a, const Waypoint& b) {
    MotionStep step;
    int longest_ms = 0, current_ma = 0;
    for (int ch = 0; ch < arm::kChannelCount; ++ch) {
        const auto i = static_cast<std::size_t>(ch);
        if (a.pulses[i] == b.pulses[i]) continue;
        step.targets.push_back({ch, b.pulses[i], 0});
        longest_ms = std::max(longest_ms,
                              ramp_ms(b.pulses[i] - a.pulses[i], model.channels[i].speed_us_per_s));
        current_ma += model.channels[i].current_ma;
    }
    if (current_ma > model.budget_ma) {
        return make_error("over_budget", "the joints moving together draw " +
                                             std::to_string(current_ma) + " mA, more than the " +
                                             std::to_string(model.budget_ma) + " mA budget");
    }
    step.duration_ms = longest_ms;
    return step;
}

}  // namespace

Result<MotionPlan> plan_straight_line(const MotionModel& model, const ArmState& from,
                                      const arm::Pose& to) {
    // The target's own reason comes first: a point out of reach must say so, not name the joint
    // limit that some waypoint on the way to it happens to hit.
    if (const auto end = arm::solve_ik(model.arm, to, from.q); !end.ok())
        return make_error(end.error().code, "target " + mm(to.position_m) + ": " + end.error().message);
    const Line line{arm::grip_pose(model.arm.geometry, from.q), to};
    const auto waypoints = sample_line(model, from, line);
    if (!waypoints.ok()) return waypoints.error();

    MotionPlan plan = hold_at(waypoints->back().state);
    int t_ms = 0;
    for (std::size_t i = 1; i < waypoints->size(); ++i) {
        auto step = group_step(model, (*waypoints)[i - 1], (*waypoints)[i]);
        if (!step.ok()) return step.error();
        if (step->targets.empty()) continue;
        if (!plan.steps.empty()) step->after = plan.steps.back().channels();
        step->start_s = t_ms / 1000.0;
        t_ms += group_ms(step->duration_ms);
        step->finish_s = t_ms / 1000.0;
        plan.steps.push_back(std::move(step.value()));
    }
    return plan;
}

}  // namespace armd::motion
