#pragma once
// Static gravity load: what each servo must hold at a pose, against what it is rated for.
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "arm/arm_config.hpp"
#include "arm/joint.hpp"
#include "common/result.hpp"

namespace armd::arm {

inline constexpr double kGravity_m_per_s2 = 9.80665;

// Holding torque per joint in N·m: the torque the servo must apply to keep the pose with zero
// velocity (positive turns the joint its positive way), the convention of inverse dynamics.
using JointTorques = Eigen::Matrix<double, kJointCount, 1>;

JointTorques gravity_torques(const ArmConfig& arm, const JointVector& q, double payload_kg);

struct TorqueLoad {
    double torque_nm = 0.0;
    double rated_nm = 0.0;

    double ratio() const { return std::abs(torque_nm) / rated_nm; }
    bool within_rating() const { return std::abs(torque_nm) <= rated_nm; }
};

std::array<TorqueLoad, kJointCount> torque_loads(const ArmConfig& arm, const JointVector& q,
                                                 double payload_kg);

struct PayloadLimit {
    double max_payload_kg = 0.0;
    int limiting_joint = -1;   // the joint that reaches its rating first; -1: no joint ever does
};

// The heaviest payload at the grip point every servo can hold at q. Error code "overloaded" when
// some servo cannot hold the arm there even empty.
Result<PayloadLimit> max_payload(const ArmConfig& arm, const JointVector& q);

// The paper's torque pose: every joint at zero, the arm stretched out horizontally.
inline JointVector stretched_pose() { return JointVector::Zero(); }

// Unit conversion for output: kg·cm (a kilogram-force at one centimetre) per N·m.
inline constexpr double kKgCmPerNm = 1.0 / (kGravity_m_per_s2 * 0.01);

}  // namespace armd::arm
