#pragma once
// Where an object of a class goes in a mode: a bucket's drop point, or the next free slot of the
// class's placement area. A job starts with every area empty (clear them before a mode-3 job)
// and fills slots in order.
#include <Eigen/Core>
#include <string>

#include "arm/arm_config.hpp"
#include "common/result.hpp"
#include "sorting/sort_mode.hpp"
#include "sorting/taught_poses.hpp"
#include "store/records.hpp"

namespace armd::sorting {

struct Destination {
    std::string name;          // as stored: "bucket", "bucket_left", "bucket_right", "area_short#0", ...
    Eigen::Vector3d point_m;   // the grip point over it: a bucket's taught drop point, a slot's centre
    bool is_slot = false;      // set down at the surface, rather than dropped from the point
};

class Destinations {
public:
    Destinations(const arm::ArmConfig& arm, const TaughtPoses& poses, SortMode mode);

    // The place for the next object of this class. Error code "area_full" with a message that says
    // which area and how to go on.
    Result<Destination> next(store::HeightClass height_class) const;
    // The object went there: its slot is taken.
    void fill(store::HeightClass height_class);

private:
    const arm::ArmConfig& arm_;
    const TaughtPoses& poses_;
    SortMode mode_;
    int next_short_ = 0;
    int next_tall_ = 0;
};

}  // namespace armd::sorting
