#pragma once
// The shipped arm config and scenarios, and posing the simulated arm through the IK.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "arm/config_loader.hpp"
#include "arm/inverse_kinematics.hpp"
#include "sim/world.hpp"

namespace armd::sim::testing {

inline arm::ArmConfig shipped_arm() { return arm::load_arm_config(ARMD_CONFIG_DIR "/al5d.json").value(); }

inline sensor::SensorModel shipped_sensor() {
    std::ifstream in(ARMD_CONFIG_DIR "/al5d.json");
    return sensor::sensor_model_from_config(nlohmann::json::parse(in)).value();
}

inline Scenario scenario(const std::string& name) {
    return load_scenario(ARMD_CONFIG_DIR "/scenarios/" + name + ".json").value();
}

// The measuring pose of docs/simulator.md: grip point 165 mm out, 93 mm up, pointing down.
inline arm::Pose measuring_pose() {
    arm::Pose pose;
    pose.position_m = {0.165, 0.0, 0.093};
    pose.pitch_rad = -M_PI / 2;
    return pose;
}

inline arm::Pose grip_down_at(double x, double y, double z) {
    arm::Pose pose;
    pose.position_m = {x, y, z};
    pose.pitch_rad = -M_PI / 2;
    return pose;
}

// Pulses (by channel) that put the grip frame at the pose; the gripper channel is left out.
inline std::array<double, 6> pulses_for(const arm::ArmConfig& arm, const arm::Pose& pose) {
    arm::JointVector start = arm::JointVector::Zero();
    start[1] = M_PI / 2;
    start[2] = -M_PI / 2;
    const auto q = arm::solve_ik(arm, pose, start);
    EXPECT_TRUE(q.ok()) << (q.ok() ? "" : q.error().message);
    std::array<double, 6> pulses{};
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& joint = arm.joints[static_cast<std::size_t>(i)];
        pulses[static_cast<std::size_t>(joint.channel)] = arm::pulse_for_angle(joint.calibration, (*q)[i]).value();
    }
    return pulses;
}

// Commands the pose and steps the world until every servo has arrived.
inline void pose_world(World& world, const arm::Pose& pose, double gripper_us) {
    const auto pulses = pulses_for(world.arm(), pose);
    for (int ch = 0; ch < kServoCount; ++ch) world.command_pulse(ch, pulses[static_cast<std::size_t>(ch)]);
    world.command_pulse(world.arm().gripper.channel, gripper_us);
    for (int i = 0; i < 300; ++i) world.step(0.01);
}

}  // namespace armd::sim::testing
