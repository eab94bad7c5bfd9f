#pragma once
// The poses the operator matches the real arm to, two per joint: each is one a person can check
// by eye with a set square (vertical, horizontal, in line, 45°), the other joints placed so the
// arm stays clear of the table. The page draws `pose`; the operator jogs `joint` until the real
// arm looks like `looks_like`.
#include <array>
#include <string>

#include "arm/joint.hpp"

namespace armd::calibration {

struct ReferencePose {
    double angle_rad = 0.0;   // the calibrated joint's angle in this pose
    std::string looks_like;   // what the operator sees when the real arm matches
    arm::JointVector pose;    // every joint, for drawing
};

using JointReferences = std::array<ReferencePose, 2>;

const JointReferences& reference_poses(int joint);

}  // namespace armd::calibration
