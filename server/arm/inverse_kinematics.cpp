#include "arm/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

namespace armd::arm {

namespace {

constexpr double kPi = std::numbers::pi;
// Rounding can push a target on the stretched or folded boundary just past |cos| = 1.
constexpr double kReachTolerance = 1e-12;
// Below this horizontal distance the base heading is numerically meaningless.
constexpr double kAxisRadius_m = 1e-6;

std::string mm(double metres) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f mm", metres * 1000.0);
    return buffer;
}

bool inside_limits(const ArmConfig& arm, const JointVector& q) {
    for (int i = 0; i < kJointCount; ++i) {
        if (!arm.joints[i].limits.contains(q[i])) return false;
    }
    return true;
}

// Rounding never moves the angles combined below by more than a few turns.
double wrap_bounded(double rad) {
    while (rad > kPi) rad -= 2.0 * kPi;
    while (rad <= -kPi) rad += 2.0 * kPi;
    return rad;
}

// The planar problem both base headings share. In the arm's own vertical plane (horizontal axis
// u along the base heading) the turned heading sees the grip point at u = -r and a world pitch
// psi as pi - psi, so its wrist centre is the mirror image of the facing one: the same elbow
// angle, and shoulder angles mirrored through the vertical.
struct Planar {
    double wu_m, wz_m;          // wrist centre from the shoulder axis, facing plane
    double reach_sq;            // its squared distance
    double elbow_rad;           // |q3|
    double wrist_dir_rad;       // atan2(wz, wu)
    double offset_rad;          // angle at the shoulder between upper arm and wrist direction
    double offset_sin, offset_cos;
};

IkSolution make_solution(const ArmConfig& arm, const Planar& p, const Pose& target,
                         double heading, bool flipped, bool up) {
    const Geometry& g = arm.geometry;
    // Bending the elbow negatively lifts it above the shoulder-wrist line in the arm's plane;
    // from the turned heading the plane is seen from behind.
    const double bend = up != flipped ? -1.0 : 1.0;
    const double q3 = bend * p.elbow_rad;
    const double facing_q2 = p.wrist_dir_rad - bend * (flipped ? -1.0 : 1.0) * p.offset_rad;
    const double q2 = flipped ? kPi - facing_q2 : facing_q2;
    const double pitch = flipped ? kPi - target.pitch_rad : target.pitch_rad;

    IkSolution s;
    s.q << wrap_bounded(heading + (flipped ? kPi : 0.0)), wrap_bounded(q2), q3,
        wrap_bounded(pitch - q2 - q3), wrap_bounded(target.roll_rad + (flipped ? kPi : 0.0));
    s.base_flipped = flipped;
    s.elbow_up = up;
    s.within_limits = inside_limits(arm, s.q);
    // sin(q2) without another trig call: q2 = wrist direction -/+ offset, both known as vectors.
    const double sin_facing_q2 =
        (p.wz_m * p.offset_cos - bend * (flipped ? -1.0 : 1.0) * p.wu_m * p.offset_sin) /
        std::sqrt(p.reach_sq);
    const double elbow_z = g.base_height_m + g.upper_arm_m * sin_facing_q2;
    const double wrist_z = g.base_height_m + p.wz_m;
    s.clears_table = std::min(elbow_z, wrist_z) >= g.table_z_m - kReachTolerance;
    return s;
}

}  // namespace

Result<IkCandidates> ik_candidates(const ArmConfig& arm, const Pose& target_in) {
    const Geometry& g = arm.geometry;
    Pose target = target_in;
    target.roll_rad = wrap_angle(target.roll_rad);
    target.pitch_rad = wrap_angle(target.pitch_rad);
    const Eigen::Vector3d& p = target.position_m;
    if (p.z() < g.table_z_m) {
        return make_error("below_table", "grip point z " + mm(p.z()) +
                                             " is below the work surface at " + mm(g.table_z_m));
    }
    const double r = std::hypot(p.x(), p.y());
    if (r < kAxisRadius_m) {
        return make_error("singular", "grip point lies on the base axis: base angle undefined");
    }
    Planar planar;
    planar.wu_m = r - g.tool_m * std::cos(target.pitch_rad);
    planar.wz_m = p.z() - g.base_height_m - g.tool_m * std::sin(target.pitch_rad);
    planar.reach_sq = planar.wu_m * planar.wu_m + planar.wz_m * planar.wz_m;
    if (planar.reach_sq < kAxisRadius_m * kAxisRadius_m) {
        return make_error("singular", "wrist centre on the shoulder axis: shoulder angle undefined");
    }
    const double a = g.upper_arm_m, b = g.forearm_m;
    const double cos_elbow = (planar.reach_sq - a * a - b * b) / (2.0 * a * b);
    if (std::abs(cos_elbow) > 1.0 + kReachTolerance) {
        return make_error("out_of_reach", "wrist centre " + mm(std::sqrt(planar.reach_sq)) +
                                              " from the shoulder; the arm reaches " +
                                              mm(std::abs(a - b)) + " to " + mm(a + b));
    }
    const double c = std::clamp(cos_elbow, -1.0, 1.0);
    const double s = std::sqrt(1.0 - c * c);
    planar.elbow_rad = std::atan2(s, c);
    planar.wrist_dir_rad = std::atan2(planar.wz_m, planar.wu_m);
    // With the elbow bent by +|q3| the wrist lies this far round from the upper arm.
    planar.offset_sin = b * s;
    planar.offset_cos = a + b * c;
    planar.offset_rad = std::atan2(planar.offset_sin, planar.offset_cos);
    const double norm = std::hypot(planar.offset_sin, planar.offset_cos);
    planar.offset_sin /= norm;
    planar.offset_cos /= norm;

    const double heading = std::atan2(p.y(), p.x());
    // Order: facing elbow up, facing elbow down, turned elbow up, turned elbow down.
    return IkCandidates{make_solution(arm, planar, target, heading, false, true),
                        make_solution(arm, planar, target, heading, false, false),
                        make_solution(arm, planar, target, heading, true, true),
                        make_solution(arm, planar, target, heading, true, false)};
}

Result<int> choose_solution(const IkCandidates& candidates, const JointVector& current) {
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    bool any_in_limits = false;
    for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
        any_in_limits = any_in_limits || candidates[i].within_limits;
        if (!candidates[i].usable()) continue;
        const double distance = (candidates[i].q - current).squaredNorm();
        if (distance < best_distance) {
            best = i;
            best_distance = distance;
        }
    }
    if (best >= 0) return best;
    if (any_in_limits) {
        return make_error("below_table",
                          "every solution inside the joint limits puts the elbow or wrist below "
                          "the work surface");
    }
    return make_error("joint_limit", "every solution needs a joint beyond its limits");
}

Result<JointVector> solve_ik(const ArmConfig& arm, const Pose& target,
                             const JointVector& current) {
    const auto candidates = ik_candidates(arm, target);
    if (!candidates.ok()) return candidates.error();
    const auto chosen = choose_solution(candidates.value(), current);
    if (!chosen.ok()) return chosen.error();
    return candidates.value()[static_cast<std::size_t>(chosen.value())].q;
}

}  // namespace armd::arm
