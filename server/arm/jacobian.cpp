#include "arm/jacobian.hpp"

#include "arm/kinematics.hpp"

namespace armd::arm {

Jacobian jacobian(const Geometry& geometry, const JointVector& q) {
    const LinkFrames frames = link_frames(geometry, q);
    const Eigen::Vector3d grip = frames[kJointCount].translation();
    Jacobian j;
    // Column i: joint i turns about z of D-H frame i-1 through that frame's origin.
    for (int i = 0; i < kJointCount; ++i) {
        const Eigen::Vector3d axis = frames[i].linear().col(2);
        j.block<3, 1>(0, i) = axis.cross(grip - frames[i].translation());
        j.block<3, 1>(3, i) = axis;
    }
    return j;
}

}  // namespace armd::arm
