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

Result<Destination> Destinations::next(store::HeightClass height_class) const {
    const bool tall = height_class == store::HeightClass::tall_object;
    switch (mode_) {
        case SortMode::bucket:
            return Destination{"bucket", grip_point(arm_, poses_.bucket), false};
        case SortMode::by_bucket:
            return tall ? Destination{"bucket_right", grip_point(arm_, poses_.bucket_right), false}
                        : Destination{"bucket_left", grip_point(arm_, poses_.bucket_left), false};
        case SortMode::by_area: break;
    }
    const PlacementArea& area = tall ? poses_.area_tall : poses_.area_short;
    const int slot = tall ? next_tall_ : next_short_;
    const std::string name = tall ? "area_tall" : "area_short";
    if (slot >= area.grid.slot_count())
        return make_error("area_full", "the " + std::string(tall ? "tall" : "short") + " placement area is full (" +
                                           std::to_string(area.grid.slot_count()) +
                                           " slots): empty it and start a new job");
    Eigen::Vector3d point = grip_point(arm_, area.slot0);
    point.head<2>() += area.grid.offset(slot);
    return Destination{name + "#" + std::to_string(slot), point, true};
}

void Destinations::fill(store::HeightClass height_class) {
    if (mode_ != SortMode::by_area) return;
    ++(height_class == store::HeightClass::tall_object ? next_tall_ : next_short_);
}

}  // namespace armd::sorting
