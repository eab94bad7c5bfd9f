#pragma once
// The simulated arm's surroundings: the servos as bodies, the objects on the table, the gripper
// taking and letting go of them, the feeder, the IR sensor's optics and the supply current.
// Pure and deterministic for a given seed: the Simulator owns time and feeds it steps.
#include <deque>
#include <nlohmann/json_fwd.hpp>
#include <random>
#include <vector>

#include "arm/arm_config.hpp"
#include "sensor/sensor_config.hpp"
#include "sim/ir_optics.hpp"
#include "sim/scenario.hpp"
#include "sim/servo_bank.hpp"

namespace armd::sim {

enum class SensorFault { none, stuck, noisy };

struct IrOutput {
    double distance_m;  // what the ray met, before the sensor's curve
    double volts;
    std::uint16_t raw;
};

class World {
public:
    World(arm::ArmConfig arm, sensor::SensorModel sensor, Scenario scenario, unsigned seed = 1);

    // A pulse from the board's servo output, in microseconds; 0 = no pulse.
    void command_pulse(int channel, double pulse_us) { servos_.command(channel, pulse_us); }
    void step(double dt_s);
    // One conversion of the sensor as the ADC sees it now, with noise and any injected fault.
    IrOutput sample_ir();
    void set_sensor_fault(SensorFault fault) { sensor_fault_ = fault; }
    // The joint's travel ends at these true angles (min, max): its servo stalls there.
    void set_end_stops(int joint, double min_rad, double max_rad);

    double time_s() const { return time_s_; }
    const ServoBank& servos() const { return servos_; }
    const std::vector<SimObject>& objects() const { return objects_; }
    std::size_t waiting_objects() const { return feed_queue_.size(); }
    std::optional<int> held_object() const { return held_; }
    Eigen::Vector3d grip_point() const;
    double gripper_width_m() const;
    arm::Ray sensor_ray() const;
    double current_a() const { return servos_.total_current_a(); }
    double peak_current_a() const { return peak_current_a_; }
    const arm::ArmConfig& arm() const { return arm_; }
    double sensor_period_s() const { return sensor_.update_period_s; }

    // Ground truth for tests and `armsim`'s truth request.
    nlohmann::json truth() const;

private:
    nlohmann::json joints_deg() const;
    void feed(double dt_s);
    void update_grasp();
    bool touches(const SimObject& object, const Eigen::Vector3d& grip, double width) const;
    void grasp(SimObject& object);
    void release(SimObject& object);
    double grasp_height(const SimObject& object) const { return object.spec.height_m / 2; }
    double gripper_pulse_for_width(double width_m) const;
    double jaw_width(double pulse_us) const;  // linear through the calibration, unclamped in pulse
    SimObject* find(int id);

    arm::ArmConfig arm_;
    sensor::SensorModel sensor_;
    Scenario scenario_;
    ServoBank servos_;
    std::vector<SimObject> objects_;
    std::deque<ObjectSpec> feed_queue_;
    double area_empty_s_ = 0.0;
    std::optional<int> held_;
    double previous_width_m_;
    double time_s_ = 0.0;
    double peak_current_a_ = 0.0;
    int next_id_ = 1;
    SensorFault sensor_fault_ = SensorFault::none;
    std::optional<IrOutput> last_ir_;
    std::mt19937 rng_;
};

}  // namespace armd::sim
