#pragma once
// The IR sensor's sweep, with the arm as the gauge: over the empty sorting area the sensor is
// lowered as far as the arm allows, then raised stop by stop, straight up and pointing down, to
// as high as it reaches there, and read at every stop. The distance at each stop is the
// calibrated arm's own: where the sensor's ray meets the table, by forward kinematics. The stops
// are 5 mm apart where sorting reads (the objects' tops and the baseline) and 10 mm beyond.
#include <boost/asio/awaitable.hpp>
#include <cstdint>
#include <functional>
#include <vector>

#include "arm/pose.hpp"
#include "common/result.hpp"
#include "sensor/curve_fit.hpp"
#include "sorting/sort_cycle.hpp"

namespace armd::sorting {

struct SweepStop {
    arm::Pose grip;           // pointing down, above the measure pose's grip point
    double distance_m = 0.0;  // sensor to table along its ray
};

// Every stop the straight line from the measure pose reaches, nearest first. Error code
// "sweep_too_short" (fewer than 6 stops: the measure pose leaves the arm no room to sweep).
Result<std::vector<SweepStop>> plan_sensor_sweep(const motion::MotionModel& model, const TaughtPose& measure);

struct SweepResult {
    std::vector<sensor::SweepPoint> points;  // in the order read, nearest first
    double arm_time_s = 0.0;                 // on the board's clock, measure pose to measure pose
};

// From the measure pose through every stop and back; `on_point` hears each point as it is read
// (its index and the stop count). Error codes: those of the moves and of the readings.
boost::asio::awaitable<Result<SweepResult>> run_sensor_sweep(
    SortContext context, const std::vector<SweepStop>& stops,
    const std::function<void(const sensor::SweepPoint&, std::size_t index, std::size_t total)>& on_point);

}  // namespace armd::sorting
