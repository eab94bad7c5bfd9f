#include "sim/ir_optics.hpp"

namespace armd::sim {
namespace {

// Distance along the ray to the horizontal plane z, if it lies ahead.
std::optional<double> to_plane(const arm::Ray& ray, double z) {
    if (std::abs(ray.direction.z()) < 1e-9) return std::nullopt;
    const double t = (z - ray.origin_m.z()) / ray.direction.z();
    return t > 0 ? std::optional<double>(t) : std::nullopt;
}

}  // namespace

std::optional<RayHit> cast_ray(const arm::Ray& ray, double table_z_m, const std::vector<SimObject>& objects) {
    std::optional<RayHit> nearest;
    const auto consider = [&](double t, int id) {
        if (!nearest || t < nearest->distance_m) nearest = RayHit{t, id};
    };
    if (auto t = to_plane(ray, table_z_m)) consider(*t, -1);
    for (const auto& object : objects) {
        const auto t = to_plane(ray, object.top_z_m());
        if (!t) continue;
        const Eigen::Vector3d point = ray.origin_m + *t * ray.direction;
        if (object.covers(point.head<2>())) consider(*t, object.id);
    }
    return nearest;
}

}  // namespace armd::sim
