#pragma once
// Where the arm is between moves: the five joint angles and the gripper's jaw opening. Plans start
// from one and end in another, so they compose without asking the device.
#include "arm/joint.hpp"

namespace armd::motion {

struct ArmState {
    arm::JointVector q = arm::JointVector::Zero();
    double gripper_width_m = 0.0;
};

}  // namespace armd::motion
