#include "arm/statics.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "arm/kinematics.hpp"
#include "arm/mass_model.hpp"

namespace armd::arm {

JointTorques gravity_torques(const ArmConfig& arm, const JointVector& q, double payload_kg) {
    const LinkFrames frames = link_frames(arm.geometry, q);
    const MassModel masses = mass_model(arm, payload_kg);
    const Eigen::Vector3d weight_dir = -Eigen::Vector3d::UnitZ();
    JointTorques torque = JointTorques::Zero();
    for (int link = 0; link < kJointCount; ++link) {
        for (const LinkMass& m : masses[link]) {
            const Eigen::Vector3d p = frames[link + 1] * m.position_m;
            const Eigen::Vector3d weight = m.mass_kg * kGravity_m_per_s2 * weight_dir;
            // Every joint up to this link carries the weight; holding it takes the opposite of
            // the moment the weight exerts about that joint's axis.
            for (int j = 0; j <= link; ++j) {
                const Eigen::Vector3d axis = frames[j].linear().col(2);
                torque[j] -= axis.dot((p - frames[j].translation()).cross(weight));
            }
        }
    }
    return torque;
}

std::array<TorqueLoad, kJointCount> torque_loads(const ArmConfig& arm, const JointVector& q,
                                                 double payload_kg) {
    const JointTorques torque = gravity_torques(arm, q, payload_kg);
    std::array<TorqueLoad, kJointCount> loads;
    for (int i = 0; i < kJointCount; ++i) {
        loads[i] = TorqueLoad{torque[i], arm.joints[i].servo.rated_torque_nm};
    }
    return loads;
}

Result<PayloadLimit> max_payload(const ArmConfig& arm, const JointVector& q) {
    constexpr double kProbe_kg = 1.0;
    const JointTorques empty = gravity_torques(arm, q, 0.0);
    // Torque is affine in the payload, so one probe gives each joint's cost per kilogram.
    const JointTorques per_kg = gravity_torques(arm, q, kProbe_kg) - empty;
    PayloadLimit limit{std::numeric_limits<double>::infinity(), -1};
    for (int i = 0; i < kJointCount; ++i) {
        const double rated = arm.joints[i].servo.rated_torque_nm;
        if (std::abs(empty[i]) > rated) {
            return make_error("overloaded", "the " + arm.joints[i].name +
                                                " servo cannot hold the empty arm in this pose");
        }
        if (std::abs(per_kg[i]) < 1e-12) continue;
        const double room = per_kg[i] > 0.0 ? rated - empty[i] : rated + empty[i];
        const double payload = room / std::abs(per_kg[i]);
        if (payload < limit.max_payload_kg) limit = PayloadLimit{payload, i};
    }
    return limit;
}

}  // namespace armd::arm
