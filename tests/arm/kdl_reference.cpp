#include "kdl_reference.hpp"

#include <kdl/rigidbodyinertia.hpp>
#include <kdl/segment.hpp>

#include "arm/dh_chain.hpp"
#include "arm/mass_model.hpp"

namespace armd::arm::testing {

namespace {

KDL::RigidBodyInertia inertia(const std::vector<LinkMass>& masses) {
    KDL::RigidBodyInertia total = KDL::RigidBodyInertia::Zero();
    for (const LinkMass& m : masses) {
        total = total + KDL::RigidBodyInertia(
                            m.mass_kg, KDL::Vector(m.position_m.x(), m.position_m.y(),
                                                   m.position_m.z()));
    }
    return total;
}

}  // namespace

KDL::Chain kdl_chain(const ArmConfig& arm, double payload_kg) {
    const DhTable table = dh_table(arm.geometry);
    const MassModel masses = mass_model(arm, payload_kg);
    KDL::Chain chain;
    for (int i = 0; i < kJointCount; ++i) {
        const DhParameters& p = table[i];
        chain.addSegment(KDL::Segment(arm.joints[i].name, KDL::Joint(KDL::Joint::RotZ),
                                      KDL::Frame::DH(p.a_m, p.alpha_rad, p.d_m,
                                                     p.theta_offset_rad),
                                      inertia(masses[i])));
    }
    return chain;
}

KDL::JntArray to_kdl(const JointVector& q) {
    KDL::JntArray out(kJointCount);
    out.data = q;
    return out;
}

JointVector from_kdl(const KDL::JntArray& q) { return q.data; }

Eigen::Isometry3d from_kdl(const KDL::Frame& f) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
        t.translation()[r] = f.p[r];
    }
    return t;
}

KDL::Frame to_kdl(const Eigen::Isometry3d& t) {
    const auto& m = t.linear();
    return KDL::Frame(KDL::Rotation(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2),
                                    m(2, 0), m(2, 1), m(2, 2)),
                      KDL::Vector(t.translation().x(), t.translation().y(),
                                  t.translation().z()));
}

}  // namespace armd::arm::testing
