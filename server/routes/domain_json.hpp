#pragma once
// Domain values in the JSON shapes of docs/rest.md and web/src/contract.js. SI inside, units
// in every field name outside.
#include <nlohmann/json.hpp>
#include <optional>

#include "arm/arm_config.hpp"
#include "calibration/sensor_calibrator.hpp"
#include "device/device_state.hpp"
#include "flash/firmware_service.hpp"
#include "motion/motion_model.hpp"
#include "routes/domain.hpp"
#include "sorting/job.hpp"
#include "store/records.hpp"

namespace armd::routes {

nlohmann::json link_json(const device::DeviceState& state, const std::string& url);
nlohmann::json device_json(const device::DeviceState& state);
// The five joints: name, angle_deg (null when limp), pulse_us, limits, moving.
nlohmann::json joints_json(const arm::ArmConfig& arm, const device::DeviceState& state);
nlohmann::json gripper_json(const arm::ArmConfig& arm, const device::DeviceState& state);
// The grip point by forward kinematics; null unless every joint's position is known.
nlohmann::json pose_json(const arm::ArmConfig& arm, const device::DeviceState& state);
// joints, gripper and pose together: what a move route answers once the arm has arrived.
nlohmann::json arm_json(const arm::ArmConfig& arm, const device::DeviceState& state);
nlohmann::json ir_json(const device::IrSample& sample);
// The supply: its budget, what the servos reported moving draw by the planner's figures, the
// planned peak of the latest plan, and what the simulator measures (null on a real board).
nlohmann::json supply_json(const motion::MotionModel& model, const device::DeviceState& state,
                           std::optional<int> planned_peak_ma, std::optional<double> measured_ma);
// The latest sample, or null before the first.
nlohmann::json latest_ir_json(const device::DeviceState& state);

nlohmann::json counts_json(const store::JobCounts& counts);
nlohmann::json job_json(const sorting::JobSnapshot& job);
nlohmann::json stored_job_json(const store::Job& job);
nlohmann::json object_json(const store::SortedObject& object);
nlohmann::json flash_json(const flash::FlashStatus& flash);
// The `sensor_sweep` topic and the sweep in GET /api/calibration/sensor.
nlohmann::json sweep_json(const calibration::SweepStatus& sweep);
// GET /api/status and the MQTT `status` topic: the arm, the job, the supply, the lease, the MQTT link.
nlohmann::json status_json(const Domain& d, const nlohmann::json& lease);

}  // namespace armd::routes
