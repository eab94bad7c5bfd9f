#pragma once
// The joint names of the API (docs/rest.md): the five joints in chain order, then the gripper.
#include <string_view>

#include "api/body_spec.hpp"
#include "arm/joint.hpp"

namespace armd::routes {

inline constexpr int kGripper = arm::kJointCount;

// The "joint" body field: one of the names.
inline api::Field joint_field() {
    api::Field field{.name = "joint", .type = api::FieldType::string, .required = true};
    for (const auto name : arm::kJointNames) field.one_of.emplace_back(name);
    field.one_of.emplace_back("gripper");
    return field;
}

// The index of a name joint_field() accepted (kGripper for the gripper).
inline int joint_index(std::string_view name) {
    for (int i = 0; i < arm::kJointCount; ++i) {
        if (arm::kJointNames[static_cast<std::size_t>(i)] == name) return i;
    }
    return kGripper;
}

}  // namespace armd::routes
