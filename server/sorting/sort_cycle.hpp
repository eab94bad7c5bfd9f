#pragma once
// The arm-level steps of sorting one object, as the job strings them together: look at the
// sorting area, pick what stands there, make sure it came away, put it where its class goes,
// come back. Each step plans through motion and runs the plan on the device.
#include <boost/asio/awaitable.hpp>
#include <optional>
#include <string>

#include "common/result.hpp"
#include "device/device.hpp"
#include "motion/arm_state.hpp"
#include "motion/motion_model.hpp"
#include "motion/motion_plan.hpp"
#include "motion/pick_place.hpp"
#include "sensor/sensor_config.hpp"
#include "sorting/destinations.hpp"
#include "sorting/measurement.hpp"
#include "sorting/motion_executor.hpp"
#include "sorting/sensor_watch.hpp"
#include "sorting/sorting_config.hpp"

namespace armd::sorting {

// A job's (or the calibration's) view of the arm: its moves run through the executor under the
// claim it holds for its whole life, and every wait is cancelled by the claim's token.
struct SortContext {
    device::Device& device;
    MotionExecutor& motion;
    MotionClaim& claim;
    const motion::MotionModel& model;
    const sensor::SensorModel& sensor;
    const SortingConfig& config;
};

// What the measurement made of an object on the area.
struct ObjectReading {
    Reading reading;            // the one the distance came from (the higher one when raised)
    double distance_m = 0.0;    // from the measure pose
    double height_m = 0.0;
    store::HeightClass height_class = store::HeightClass::unknown;
    bool raised = false;        // resolved by a second reading from higher up
    std::string flagged;        // why the reading cannot be trusted; empty when it can
};

struct Look {
    Reading reading;                      // at the measure pose
    std::optional<ObjectReading> object;  // nothing: the area is empty
};

class SortCycle {
public:
    explicit SortCycle(SortContext context);

    // From wherever the arm is (a channel never commanded is first moved alone, at once, since
    // its position is unknown) to the start pose, then the measure pose.
    boost::asio::awaitable<Status> go_to_measure_pose();
    // At the measure pose: one reading, and a second from raise_m higher when it is ambiguous.
    boost::asio::awaitable<Result<Look>> look();
    // Pick the object look() found; the arm ends over the sorting area with the jaws closed.
    boost::asio::awaitable<Status> pick(const ObjectReading& object);
    // Back at the measure pose: true when the area is empty, so the object came away.
    boost::asio::awaitable<Result<bool>> area_cleared();
    // Placing, in two halves so the job can record the object in between: down to the release
    // point with the jaws still closed, then open and back up.
    boost::asio::awaitable<Status> lower(const Destination& destination, double object_height_m);
    boost::asio::awaitable<Status> let_go(const Destination& destination, double object_height_m);
    boost::asio::awaitable<Status> return_to_measure_pose();
    // The grip point along a straight line to `to` (the sensor's sweep over the empty area).
    boost::asio::awaitable<Status> move_straight(const arm::Pose& to, const char* what);

    // For an object found in the jaws when a job starts: where the arm stands, from the device.
    Status sync_with_device();
    // Where a held object goes back to: the sorting area's centre, as the sensor sees it.
    Destination sorting_area() const;
    // Opens the jaws where the arm stands, at a release point of a destination (slots are left
    // straight up, buckets from the drop point itself).
    boost::asio::awaitable<Status> release_here(bool is_slot);

    const motion::ArmState& arm_state() const { return state_; }

private:
    boost::asio::awaitable<Status> run(Result<motion::MotionPlan> plan, const char* what);
    boost::asio::awaitable<Status> move_unknown_channels();
    double grasp_height(double object_height_m) const;
    motion::PlaceTarget place_target(const Destination& destination, double object_height_m) const;
    motion::ArmState pose_state(const TaughtPose& pose) const { return {pose.q, pose.gripper_width_m}; }

    SortContext ctx_;
    motion::ArmState state_;
    SensorWatch watch_;
};

}  // namespace armd::sorting
