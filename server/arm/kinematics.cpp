#include "arm/kinematics.hpp"

#include <cmath>

#include "arm/dh_chain.hpp"

namespace armd::arm {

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
    // Shoulder, elbow and wrist pitch turn about parallel axes, so the arm is a planar chain in
    // the vertical plane at heading q0 and only the cumulative angles matter.
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const double q23 = q[1] + q[2];
    const double c23 = std::cos(q23), s23 = std::sin(q23);
    const double pitch = q23 + q[3];
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const double c5 = std::cos(q[4]), s5 = std::sin(q[4]);

    const double reach = g.upper_arm_m * c2 + g.forearm_m * c23 + g.tool_m * cp;
    const double height = g.base_height_m + g.upper_arm_m * s2 + g.forearm_m * s23 + g.tool_m * sp;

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

Ray sensor_ray(const ArmConfig& arm, const JointVector& q) {
    const Eigen::Isometry3d grip = grip_frame(arm.geometry, q);
    return Ray{grip * arm.sensor_mount.origin_m, grip.linear() * arm.sensor_mount.direction};
}

}  // namespace armd::arm
