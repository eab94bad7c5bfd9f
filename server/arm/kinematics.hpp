#pragma once
// Forward kinematics: joint angles to link frames, the grip point and the IR sensor's ray.
#include <Eigen/Geometry>
#include <array>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"
#include "arm/pose.hpp"

namespace armd::arm {

// frames[0] is the base frame (identity); frames[i] is D-H frame i, so frames[5] is the grip frame
// (origin at the grip point, z along the approach axis).
using LinkFrames = std::array<Eigen::Isometry3d, kJointCount + 1>;

// The whole chain, from the D-H table.
LinkFrames link_frames(const Geometry& geometry, const JointVector& q);

// The grip frame alone, in closed form: the same frame as link_frames(...)[5], for hot loops.
Eigen::Isometry3d grip_frame(const Geometry& geometry, const JointVector& q);

// The origins of frames 1, 2, 3 and 5 (shoulder, elbow, wrist, grip point), in closed form: the
// points the arm's body is drawn between, for the keep-out checks' hot loops.
std::array<Eigen::Vector3d, 4> joint_points(const Geometry& geometry, const JointVector& q);

inline Pose grip_pose(const Geometry& geometry, const JointVector& q) {
    return pose_from_frame(grip_frame(geometry, q));
}

struct Ray {
    Eigen::Vector3d origin_m;
    Eigen::Vector3d direction;   // unit length
};

// The IR sensor's optical axis in base coordinates.
Ray sensor_ray(const ArmConfig& arm, const JointVector& q);

}  // namespace armd::arm
