#pragma once
// What a 5-DOF arm of this kind can be asked for: a grip point and an approach direction in the
// vertical plane through the base axis, plus a roll about that direction. Any other orientation
// is out of its reach, so a Pose cannot express one.
#include <Eigen/Geometry>

namespace armd::arm {

// pitch: angle of the approach axis above the horizontal, measured in the vertical plane through
// the base axis and the grip point, positive pointing up and outward (-90° points straight down).
// roll: turn about the approach axis from the reference where the grip frame's x axis lies in
// that plane on the upper side (at pitch 0 it points straight up).
struct Pose {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    double pitch_rad = 0.0;
    double roll_rad = 0.0;
};

// The grip frame (z = approach axis) a pose stands for. On the base axis itself the plane is
// undefined and the +x half-plane is taken.
Eigen::Isometry3d frame_from_pose(const Pose& pose);

// Reads pitch and roll back from a grip frame whose approach axis lies in the vertical plane
// through the base axis (every frame forward kinematics produces).
Pose pose_from_frame(const Eigen::Isometry3d& grip);

// Wraps an angle to (-pi, pi].
double wrap_angle(double rad);

}  // namespace armd::arm
