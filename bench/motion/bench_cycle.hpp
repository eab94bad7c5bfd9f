#pragma once
// The sort cycle both motion benches plan.
#include <Eigen/Core>
#include <numbers>

#include "bench_must.hpp"
#include "motion/pick_place.hpp"

namespace armd::bench {

inline constexpr double kDown = -std::numbers::pi / 2.0;

// The poses until config/al5d.json carries taught ones: the measure pose puts the IR sensor
// (35 mm outward of the grip point, 45 mm behind it) 138 mm above the sorting area at 200 mm,
// the paper's empty-area baseline; a 50 mm object stands there; the bucket is to the left.
inline const Eigen::Vector3d kMeasureGrip(0.165, 0.0, 0.093);
inline const motion::PickTarget kObject{Eigen::Vector3d(0.20, 0.0, 0.05), 0.025, 0.04, 0.020, 0.0};
inline const Eigen::Vector3d kBucket(0.0, 0.20, 0.12);

}  // namespace armd::bench
