#pragma once
// The "poses" section of the config: where the arm goes, as joint angles taught from the arm
// itself (the angles it really held, so a taught pose is exactly repeatable). Cartesian targets
// (the sorting area under the sensor, the bucket's drop point, the slots of a placement area)
// follow from these through the forward kinematics.
#include <array>
#include <nlohmann/json_fwd.hpp>
#include <string_view>

#include <Eigen/Core>

#include "arm/arm_config.hpp"
#include "common/result.hpp"

namespace armd::sorting {

struct TaughtPose {
    arm::JointVector q = arm::JointVector::Zero();
    double gripper_width_m = 0.0;
};

// Slots of a placement area: slot 0 under the taught pose, then columns along x, rows along y
// (the simulator's layout convention), filled in slot order.
struct SlotGrid {
    int rows = 1;
    int cols = 1;
    Eigen::Vector2d pitch_m = Eigen::Vector2d::Zero();

    int slot_count() const { return rows * cols; }
    Eigen::Vector2d offset(int slot) const {
        return {(slot % cols) * pitch_m.x(), (slot / cols) * pitch_m.y()};
    }
};

struct PlacementArea {
    TaughtPose slot0;   // over the centre of slot 0
    SlotGrid grid;
};

struct TaughtPoses {
    TaughtPose start;
    TaughtPose measure;        // the IR sensor over the sorting area
    TaughtPose bucket;         // mode 1
    TaughtPose bucket_left;    // mode 2: short objects
    TaughtPose bucket_right;   // mode 2: tall objects
    PlacementArea area_short;  // mode 3
    PlacementArea area_tall;
};

inline constexpr std::array<std::string_view, 7> kPoseNames = {
    "start", "measure", "bucket", "bucket_left", "bucket_right", "area_short", "area_tall"};

// The pose a name teaches (an area's slot-0 pose for an area), or nullptr for an unknown name.
TaughtPose* find_pose(TaughtPoses& poses, std::string_view name);
const TaughtPose* find_pose(const TaughtPoses& poses, std::string_view name);

// Every pose present, its joints inside the arm's limits and its opening inside the gripper's
// range. Error code "invalid_config"; the message names the field ("poses.measure.joints_deg[2]").
Result<TaughtPoses> parse_poses(const nlohmann::json& section, const arm::ArmConfig& arm);

// The section as it is saved: angles in degrees, lengths in mm, rounded to what teaching resolves.
nlohmann::ordered_json poses_to_json(const TaughtPoses& poses);

}  // namespace armd::sorting
