#include "arm/mass_model.hpp"

namespace armd::arm {

namespace {

// A PointMass distance (along the link from its proximal joint) as a point in the D-H frame,
// whose origin sits at the link's far end (docs/kinematics.md).
Eigen::Vector3d in_link_frame(const Geometry& g, int link, double distance_m) {
    switch (static_cast<JointId>(link)) {
        case JointId::base: return {0.0, distance_m - g.base_height_m, 0.0};
        case JointId::shoulder: return {distance_m - g.upper_arm_m, 0.0, 0.0};
        case JointId::elbow: return {distance_m - g.forearm_m, 0.0, 0.0};
        case JointId::wrist: return {0.0, 0.0, distance_m};
        case JointId::wrist_rotate: return {0.0, 0.0, distance_m - g.tool_m};
    }
    return Eigen::Vector3d::Zero();
}

void place(std::vector<LinkMass>& on, const Geometry& g, int link,
           const std::vector<PointMass>& masses) {
    for (const PointMass& m : masses) {
        on.push_back(LinkMass{m.mass_kg, in_link_frame(g, link, m.distance_m)});
    }
}

}  // namespace

MassModel mass_model(const ArmConfig& arm, double payload_kg) {
    constexpr int kLast = static_cast<int>(JointId::wrist_rotate);
    MassModel model;
    for (int link = 0; link < kJointCount; ++link) {
        place(model[link], arm.geometry, link, arm.joints[link].masses);
    }
    place(model[kLast], arm.geometry, kLast, arm.gripper.masses);
    if (payload_kg > 0.0) model[kLast].push_back(LinkMass{payload_kg, Eigen::Vector3d::Zero()});
    return model;
}

}  // namespace armd::arm
