#include "calibration/reference_poses.hpp"

#include "common/units.hpp"

namespace armd::calibration {
namespace {

// base, shoulder, elbow, wrist, wrist rotate, in degrees (docs/kinematics.md's conventions).
arm::JointVector degrees(double base, double shoulder, double elbow, double wrist, double roll) {
    arm::JointVector q;
    q << base, shoulder, elbow, wrist, roll;
    return q * kDeg;
}

ReferencePose at(int joint, double angle_deg, std::string looks_like, const arm::JointVector& others) {
    arm::JointVector q = others;
    q[joint] = angle_deg * kDeg;
    return {angle_deg * kDeg, std::move(looks_like), q};
}

// Upper arm vertical, forearm horizontal, gripper in line: the start pose.
const arm::JointVector kUpright = degrees(0, 90, -90, 0, 0);

// Far enough apart that a degree misjudged at either costs little scale, and each far enough
// inside the joint's limits that a unit 7.5° and 5 % off can still be jogged onto it.
const std::array<JointReferences, arm::kJointCount> kReferences = {{
    {at(0, 0, "the arm points straight out, square to the table's front edge", kUpright),
     at(0, 45, "the arm points 45° to the left of straight out", kUpright)},
    {at(1, 90, "the upper arm stands vertical", kUpright),
     at(1, 135, "the upper arm leans back 45° from vertical", kUpright)},
    {at(2, -90, "the forearm is horizontal, square to the vertical upper arm", kUpright),
     at(2, -45, "the forearm rises 45° above horizontal", kUpright)},
    {at(3, 0, "the gripper is in line with the horizontal forearm", kUpright),
     at(3, -45, "the gripper tips 45° down from the forearm's line", kUpright)},
    {at(4, 0, "the jaws are level: the line between their tips is horizontal", kUpright),
     at(4, 45, "the jaws are turned 45° from level, as drawn", kUpright)},
}};

}  // namespace

const JointReferences& reference_poses(int joint) { return kReferences.at(static_cast<std::size_t>(joint)); }

}  // namespace armd::calibration
