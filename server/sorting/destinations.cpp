#include "sorting/destinations.hpp"

#include "arm/kinematics.hpp"

namespace armd::sorting {
namespace {

Eigen::Vector3d grip_point(const arm::ArmConfig& arm, const TaughtPose& pose) {
    return arm::grip_frame(arm.geometry, pose.q).translation();
}

}  // namespace

Destinations::Destinations(const arm::ArmConfig& arm, const TaughtPoses& poses, SortMode mode)
    : arm_(arm), poses_(poses), mode_(mode) {}

// The table names the taught pose of each destination; a slot placement's pose is its area's slot 0.
Result<Destination> Destinations::next(store::HeightClass height_class) const {
    const store::SortModeInfo& mode = info(mode_);
    const std::string name(store::destination_for(mode, height_class));
    if (mode.placement == store::Placement::drop) return Destination{name, grip_point(arm_, *find_pose(poses_, name)), false};
    const bool tall = height_class == store::HeightClass::tall_object;
    const PlacementArea& area = tall ? poses_.area_tall : poses_.area_short;
    const int slot = tall ? next_tall_ : next_short_;
    if (slot >= area.grid.slot_count())
        return make_error("area_full", "the " + std::string(tall ? "tall" : "short") + " placement area is full (" +
                                           std::to_string(area.grid.slot_count()) +
                                           " slots): empty it and start a new job");
    Eigen::Vector3d point = grip_point(arm_, area.slot0);
    point.head<2>() += area.grid.offset(slot);
    return Destination{name + "#" + std::to_string(slot), point, true};
}

void Destinations::fill(store::HeightClass height_class) {
    if (info(mode_).placement != store::Placement::slot) return;
    ++(height_class == store::HeightClass::tall_object ? next_tall_ : next_short_);
}

}  // namespace armd::sorting
