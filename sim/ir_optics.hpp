#pragma once
// Where the IR sensor's axis meets something: the table plane or the top face of an object.
// Object sides are not modelled: the sensor looks down on the sorting area, where only tops
// face it.
#include <optional>
#include <vector>

#include "arm/kinematics.hpp"
#include "sim/sim_object.hpp"

namespace armd::sim {

struct RayHit {
    double distance_m;
    int object_id;  // -1: the table
};

// The nearest hit in front of the sensor; nothing if the ray never comes down to the table.
std::optional<RayHit> cast_ray(const arm::Ray& ray, double table_z_m, const std::vector<SimObject>& objects);

}  // namespace armd::sim
