#include "sim/sim_object.hpp"

namespace armd::sim {

std::string_view to_string(Place place) {
    switch (place) {
        case Place::sorting_area: return "sorting_area";
        case Place::held: return "held";
        case Place::bin: return "bin";
        case Place::slot: return "slot";
        case Place::table: return "table";
    }
    return "?";
}

bool SimObject::covers(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - base_center_m.head<2>();
    if (spec.shape == Shape::cylinder) return d.norm() <= spec.size_x_m / 2;
    return std::abs(d.x()) <= spec.size_x_m / 2 && std::abs(d.y()) <= spec.size_y_m / 2;
}

}  // namespace armd::sim
