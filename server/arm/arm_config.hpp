#pragma once
// The arm as the config file describes it, in SI units. Topology is fixed (an AL5-type arm: base
// yaw, shoulder, elbow and wrist pitch in one vertical plane, wrist roll about the approach axis);
// the config gives its dimensions, servos, masses and calibration. Built by config_loader.hpp.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "arm/joint.hpp"
#include "arm/servo_calibration.hpp"

namespace armd::arm {

struct Geometry {
    double base_height_m = 0.0;   // base frame origin (foot of the base axis) to shoulder axis
    double upper_arm_m = 0.0;     // shoulder axis to elbow axis
    double forearm_m = 0.0;       // elbow axis to wrist pitch axis
    double tool_m = 0.0;          // wrist pitch axis to the grip point, along the approach axis
    double table_z_m = 0.0;       // the work surface in base coordinates (0: the base stands on it)
};

// A lumped mass on a link's centre line, at distance_m from the link's proximal joint along the
// link: for the base link upwards from the table, for the upper arm and forearm towards the next
// joint, for the wrist and wrist-rotate links along the approach axis from the wrist pitch axis.
struct PointMass {
    std::string name;
    double mass_kg = 0.0;
    double distance_m = 0.0;
};

struct JointConfig {
    std::string name;
    int channel = 0;
    int pin = 0;   // BotBoarduino digital pin
    ServoSpec servo;
    JointLimits limits;
    ServoCalibration calibration;
    std::vector<PointMass> masses;   // carried by the link this joint moves
};

struct GripperConfig {
    int channel = 4;
    int pin = 0;
    ServoSpec servo;
    GripperCalibration calibration;
    std::vector<PointMass> masses;   // on the wrist-rotate link, distances from the wrist axis
};

struct SupplyConfig {
    double budget_a = 0.0;   // what the servo adapter can deliver
};

// The IR sensor's optical origin and viewing direction in the grip frame (z = approach axis,
// x = the side the sensor sits on at zero roll, see docs/kinematics.md).
struct SensorMount {
    Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();   // unit length
};

struct ArmConfig {
    std::string name;
    Geometry geometry;
    std::array<JointConfig, kJointCount> joints;
    GripperConfig gripper;
    SupplyConfig supply;
    SensorMount sensor_mount;

    const JointConfig& joint(JointId id) const { return joints[static_cast<int>(id)]; }
};

}  // namespace armd::arm
