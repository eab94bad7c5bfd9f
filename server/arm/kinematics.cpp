#include "arm/kinematics.hpp"

#include <cmath>

#include "arm/dh_chain.hpp"

namespace armd::arm {

namespace {

// Shoulder, elbow and wrist pitch turn about parallel axes, so the arm is a planar chain in the
// vertical plane at heading q0 and only the cumulative angles matter: these are all the closed
// forms need.
struct PlanarChain {
    explicit PlanarChain(const JointVector& q)
        : c1(std::cos(q[0])), s1(std::sin(q[0])), c2(std::cos(q[1])), s2(std::sin(q[1])),
          c23(std::cos(q[1] + q[2])), s23(std::sin(q[1] + q[2])),
          cp(std::cos(q[1] + q[2] + q[3])), sp(std::sin(q[1] + q[2] + q[3])) {}
    double c1, s1, c2, s2, c23, s23, cp, sp;
};

}  // namespace

LinkFrames link_frames(const Geometry& geometry, const JointVector& q) {
    const DhTable table = dh_table(geometry);
    LinkFrames frames;
    frames[0] = Eigen::Isometry3d::Identity();
    for (int i = 0; i < kJointCount; ++i) {
        frames[i + 1] = frames[i] * dh_transform(table[i], q[i]);
    }
    return frames;
}

Eigen::Isometry3d grip_frame(const Geometry& g, const JointVector& q) {
    const PlanarChain p(q);
    const double c1 = p.c1, s1 = p.s1, cp = p.cp, sp = p.sp;
    const double c5 = std::cos(q[4]), s5 = std::sin(q[4]);
    const double reach = g.upper_arm_m * p.c2 + g.forearm_m * p.c23 + g.tool_m * cp;
    const double height = g.base_height_m + g.upper_arm_m * p.s2 + g.forearm_m * p.s23 + g.tool_m * sp;

    const Eigen::Vector3d approach(c1 * cp, s1 * cp, sp);
    const Eigen::Vector3d x_ref(-c1 * sp, -s1 * sp, cp);
    const Eigen::Vector3d y_ref(s1, -c1, 0.0);

    Eigen::Isometry3d frame;
    frame.linear().col(0) = c5 * x_ref + s5 * y_ref;
    frame.linear().col(1) = c5 * y_ref - s5 * x_ref;
    frame.linear().col(2) = approach;
    frame.translation() << c1 * reach, s1 * reach, height;
    frame.makeAffine();
    return frame;
}

std::array<Eigen::Vector3d, 4> joint_points(const Geometry& g, const JointVector& q) {
    const PlanarChain p(q);
    const auto at = [&](double reach, double height) { return Eigen::Vector3d(p.c1 * reach, p.s1 * reach, height); };
    const double elbow_r = g.upper_arm_m * p.c2, elbow_z = g.base_height_m + g.upper_arm_m * p.s2;
    const double wrist_r = elbow_r + g.forearm_m * p.c23, wrist_z = elbow_z + g.forearm_m * p.s23;
    return {at(0.0, g.base_height_m), at(elbow_r, elbow_z), at(wrist_r, wrist_z),
            at(wrist_r + g.tool_m * p.cp, wrist_z + g.tool_m * p.sp)};
}

Ray sensor_ray(const ArmConfig& arm, const JointVector& q) {
    const Eigen::Isometry3d grip = grip_frame(arm.geometry, q);
    return Ray{grip * arm.sensor_mount.origin_m, grip.linear() * arm.sensor_mount.direction};
}

}  // namespace armd::arm
