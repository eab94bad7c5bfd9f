#pragma once
// From readings to what stands on the sorting area: empty or not, how tall, which class. The
// GP2Y0A21 is ambiguous closer than about 10 cm, which is exactly where tall objects are, so an
// ambiguous reading is only ever resolved by a second one from higher up that agrees with it.
#include <optional>

#include "sensor/sensor_config.hpp"
#include "sorting/measurement.hpp"
#include "sorting/sort_settings.hpp"
#include "store/records.hpp"

namespace armd::sorting {

// Something stands under the sensor: a reading closer than the baseline less the margin, or one
// in the ambiguous near range (an empty area never reads there).
bool occupied(const Reading& reading, const Thresholds& thresholds);

// Tall when the surface is closer than the threshold (ERRATA), short from there to the baseline.
store::HeightClass classify(double distance_m, const Thresholds& thresholds);

// The distance from the measure pose, given an ambiguous reading there and one taken raise_m
// higher: the one distance d whose voltage matches the lower reading and whose d + raise_m matches
// the higher one, each within consistency_v, on whichever branches they lie. Nothing when no
// distance fits both, or when distances apart on different branches do, with distances that
// clearly miss between them (the rise cannot tell them apart).
std::optional<double> resolve_ambiguous(const Reading& low, const Reading& high, double raise_m,
                                        const sensor::SensorModel& sensor, double consistency_v);

}  // namespace armd::sorting
