#pragma once
// One object in the simulated world and where it is.
#include <Eigen/Core>
#include <string>

#include "sim/scenario.hpp"

namespace armd::sim {

enum class Place { sorting_area, held, bin, slot, table };

std::string_view to_string(Place place);

struct SimObject {
    int id = 0;
    ObjectSpec spec;
    Place place = Place::sorting_area;
    Eigen::Vector3d base_center_m = Eigen::Vector3d::Zero();  // centre of its bottom face
    std::string location;  // the bin's or placement area's name
    int slot = -1;

    double top_z_m() const { return base_center_m.z() + spec.height_m; }
    // Whether a point seen from above (x, y) falls on the object's top face.
    bool covers(const Eigen::Vector2d& p) const;
};

}  // namespace armd::sim
