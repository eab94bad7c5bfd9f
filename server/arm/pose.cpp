#include "arm/pose.hpp"

#include <cmath>
#include <numbers>

namespace armd::arm {

namespace {

// Unit vector from the base axis towards the grip point, in the horizontal plane.
Eigen::Vector3d outward(const Eigen::Vector3d& position) {
    const double heading = std::atan2(position.y(), position.x());
    return {std::cos(heading), std::sin(heading), 0.0};
}

}  // namespace

double wrap_angle(double rad) {
    const double wrapped = std::remainder(rad, 2.0 * std::numbers::pi);
    return wrapped <= -std::numbers::pi ? wrapped + 2.0 * std::numbers::pi : wrapped;
}

Eigen::Isometry3d frame_from_pose(const Pose& pose) {
    const Eigen::Vector3d out = outward(pose.position_m);
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const double cp = std::cos(pose.pitch_rad), sp = std::sin(pose.pitch_rad);
    const Eigen::Vector3d approach = cp * out + sp * up;
    const Eigen::Vector3d x_ref = -sp * out + cp * up;
    const Eigen::Vector3d y_ref = approach.cross(x_ref);
    const double cr = std::cos(pose.roll_rad), sr = std::sin(pose.roll_rad);
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.linear().col(0) = cr * x_ref + sr * y_ref;
    frame.linear().col(1) = -sr * x_ref + cr * y_ref;
    frame.linear().col(2) = approach;
    frame.translation() = pose.position_m;
    return frame;
}

Pose pose_from_frame(const Eigen::Isometry3d& grip) {
    const Eigen::Vector3d out = outward(grip.translation());
    const Eigen::Vector3d approach = grip.linear().col(2);
    const Eigen::Vector3d x_axis = grip.linear().col(0);
    Pose pose;
    pose.position_m = grip.translation();
    pose.pitch_rad = std::atan2(approach.z(), approach.dot(out));
    const double cp = std::cos(pose.pitch_rad), sp = std::sin(pose.pitch_rad);
    const Eigen::Vector3d x_ref = -sp * out + cp * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d y_ref = approach.cross(x_ref);
    pose.roll_rad = std::atan2(x_axis.dot(y_ref), x_axis.dot(x_ref));
    return pose;
}

}  // namespace armd::arm
