#pragma once
// The joint names of the API (docs/rest.md): the five joints in chain order, then the gripper.
#include <array>
#include <nlohmann/json.hpp>
#include <string_view>

#include "arm/joint.hpp"
#include "routes/body.hpp"

namespace armd::routes {

inline constexpr int kGripper = arm::kJointCount;

// The "joint" field as an index (kGripper for the gripper). Error "invalid_request".
inline Result<int> joint_field(const nlohmann::json& body) {
    const auto name = required_string(body, "joint");
    if (!name) return name.error();
    for (int i = 0; i < arm::kJointCount; ++i) {
        if (arm::kJointNames[static_cast<std::size_t>(i)] == *name) return i;
    }
    if (*name == "gripper") return kGripper;
    return field_error("joint", "must be one of base, shoulder, elbow, wrist, wrist_rotate, gripper");
}

}  // namespace armd::routes
