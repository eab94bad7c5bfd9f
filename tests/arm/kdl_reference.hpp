#pragma once
// The arm as an Orocos KDL chain built from the same D-H table and lumped masses as armd_arm,
// so tests and benchmarks can check our closed forms against a general-purpose library.
#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"

namespace armd::arm::testing {

// One segment per joint (RotZ joint, Frame::DH tip); each segment's inertia holds the point
// masses its link carries, the payload on the last one.
KDL::Chain kdl_chain(const ArmConfig& arm, double payload_kg);

KDL::JntArray to_kdl(const JointVector& q);
JointVector from_kdl(const KDL::JntArray& q);
Eigen::Isometry3d from_kdl(const KDL::Frame& f);
KDL::Frame to_kdl(const Eigen::Isometry3d& t);

}  // namespace armd::arm::testing
