#include "arm/dh_chain.hpp"

#include <cmath>
#include <numbers>

namespace armd::arm {

DhTable dh_table(const Geometry& g) {
    constexpr double kQuarter = std::numbers::pi / 2.0;
    // The +90° offset on the wrist turns z4 from the pitch axis onto the approach axis, so the
    // wrist roll (joint 5) turns about the gripper's own axis and all-zero is a straight arm.
    return DhTable{{
        {0.0, kQuarter, g.base_height_m, 0.0},
        {g.upper_arm_m, 0.0, 0.0, 0.0},
        {g.forearm_m, 0.0, 0.0, 0.0},
        {0.0, kQuarter, 0.0, kQuarter},
        {0.0, 0.0, g.tool_m, 0.0},
    }};
}

Eigen::Isometry3d dh_transform(const DhParameters& p, double q_rad) {
    const double theta = q_rad + p.theta_offset_rad;
    const double ct = std::cos(theta), st = std::sin(theta);
    const double ca = std::cos(p.alpha_rad), sa = std::sin(p.alpha_rad);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() << ct, -st * ca, st * sa,
                  st, ct * ca, -ct * sa,
                  0.0, sa, ca;
    t.translation() << p.a_m * ct, p.a_m * st, p.d_m;
    return t;
}

}  // namespace armd::arm
