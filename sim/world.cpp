#include "sim/world.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "arm/kinematics.hpp"
#include "common/units.hpp"

namespace armd::sim {
namespace {

constexpr double kNoiseV = 0.008;        // the GP2Y0A21's output ripple, typical
constexpr double kFaultNoiseV = 0.25;    // an injected noisy sensor
constexpr double kFarDistanceM = 1.5;    // the ray goes nowhere near the table

std::deque<ObjectSpec> feed_order(const Scenario& s, std::mt19937& rng) {
    std::deque<ObjectSpec> queue;
    if (s.feed.mode == FeedMode::random) {
        std::uniform_int_distribution<std::size_t> pick(0, s.objects.size() - 1);
        for (int i = 0; i < s.feed.count; ++i) queue.push_back(s.objects[pick(rng)]);
    } else {
        const std::size_t count = s.feed.count > 0 ? static_cast<std::size_t>(s.feed.count) : s.objects.size();
        for (std::size_t i = 0; i < count; ++i) queue.push_back(s.objects[i % s.objects.size()]);
    }
    return queue;
}

nlohmann::json mm3(const Eigen::Vector3d& p) { return {p.x() * 1000, p.y() * 1000, p.z() * 1000}; }

}  // namespace

World::World(arm::ArmConfig arm, sensor::SensorModel sensor, Scenario scenario, unsigned seed)
    : arm_(std::move(arm)),
      sensor_(std::move(sensor)),
      scenario_(std::move(scenario)),
      servos_(arm_),
      rng_(seed ^ scenario_.feed.seed) {
    feed_queue_ = feed_order(scenario_, rng_);
    previous_width_m_ = gripper_width_m();
}

Eigen::Vector3d World::grip_point() const {
    return arm::grip_frame(arm_.geometry, servos_.joint_angles(arm_)).translation();
}

arm::Ray World::sensor_ray() const { return arm::sensor_ray(arm_, servos_.joint_angles(arm_)); }

double World::jaw_width(double pulse_us) const {
    const auto& cal = arm_.gripper.calibration;
    const double f = (pulse_us - cal.open_us) / (cal.closed_us - cal.open_us);
    return std::max(0.0, cal.open_width_m + f * (cal.closed_width_m - cal.open_width_m));
}

void World::set_end_stops(int joint, double min_rad, double max_rad) {
    const auto& cal = arm_.joints[static_cast<std::size_t>(joint)].calibration;
    // The calibration without its range check: a stop may lie beyond what the board can give.
    const auto pulse = [&cal](double q) { return cal.neutral_us + cal.direction * cal.us_per_rad * (q - cal.neutral_rad); };
    auto& servo = servos_.servo(arm_.joints[static_cast<std::size_t>(joint)].channel);
    servo.end_min_us = std::min(pulse(min_rad), pulse(max_rad));
    servo.end_max_us = std::max(pulse(min_rad), pulse(max_rad));
}

double World::gripper_width_m() const { return jaw_width(servos_.servo(arm_.gripper.channel).position_us); }

double World::gripper_pulse_for_width(double width_m) const {
    const auto& cal = arm_.gripper.calibration;
    const double f = (width_m - cal.open_width_m) / (cal.closed_width_m - cal.open_width_m);
    return cal.open_us + f * (cal.closed_us - cal.open_us);
}

void World::step(double dt_s) {
    time_s_ += dt_s;
    servos_.step(dt_s);
    update_grasp();
    feed(dt_s);
    peak_current_a_ = std::max(peak_current_a_, current_a());
}

void World::feed(double dt_s) {
    const bool occupied = std::ranges::any_of(objects_, [](auto& o) { return o.place == Place::sorting_area; });
    if (occupied || feed_queue_.empty()) {
        area_empty_s_ = 0.0;
        return;
    }
    area_empty_s_ += dt_s;
    // Like an operator who waits until the arm has let go of the last object: an object put down
    // while the arm still carries one would look like a missed grasp to the check that follows
    // every pick, however slowly the host runs.
    if (area_empty_s_ < scenario_.feed.delay_s || held_) return;
    SimObject object;
    object.id = next_id_++;
    object.spec = feed_queue_.front();
    object.base_center_m = {scenario_.sorting_area.center_m.x(), scenario_.sorting_area.center_m.y(),
                            arm_.geometry.table_z_m};
    feed_queue_.pop_front();
    objects_.push_back(object);
}

bool World::touches(const SimObject& object, const Eigen::Vector3d& grip, double width) const {
    const auto& tol = scenario_.grasp;
    // Jaws that cannot open wider than the object by their play never get around it.
    const bool straddled = object.spec.width_m() + tol.width_m < arm_.gripper.calibration.open_width_m;
    const bool jaws_reached = straddled && width <= object.spec.width_m() && previous_width_m_ > object.spec.width_m();
    const double off_axis = (grip.head<2>() - object.base_center_m.head<2>()).norm();
    const double off_height = std::abs(grip.z() - (object.base_center_m.z() + grasp_height(object)));
    return jaws_reached && off_axis <= tol.position_m && off_height <= tol.height_m;
}

void World::update_grasp() {
    const Eigen::Vector3d grip = grip_point();
    const double width = gripper_width_m();
    if (held_) {
        SimObject& object = *find(*held_);
        object.base_center_m = grip - Eigen::Vector3d(0, 0, grasp_height(object));
        // Nothing but the squeeze holds it: once the jaws stand clear of it, it falls. So does it
        // from a limp gripper.
        const double commanded = servos_.servo(arm_.gripper.channel).commanded_us;
        if (commanded == 0.0 || width > object.spec.width_m() + scenario_.grasp.width_m) release(object);
    } else {
        for (auto& object : objects_) {
            if (object.place != Place::held && touches(object, grip, width)) {
                grasp(object);
                break;
            }
        }
    }
    previous_width_m_ = gripper_width_m();
}

void World::grasp(SimObject& object) {
    held_ = object.id;
    object.place = Place::held;
    object.location.clear();
    object.slot = -1;
    // The jaws stop on the object: the servo cannot close past its width.
    auto& jaw = servos_.servo(arm_.gripper.channel);
    const auto& cal = arm_.gripper.calibration;
    jaw.stop_us = gripper_pulse_for_width(object.spec.width_m());
    jaw.stop_side = cal.closed_us > cal.open_us ? 1 : -1;
    jaw.position_us = jaw.stop_side > 0 ? std::min(jaw.position_us, jaw.stop_us) : std::max(jaw.position_us, jaw.stop_us);
}

// It falls straight down from the grip point onto whatever is below.
void World::release(SimObject& object) {
    held_.reset();
    servos_.servo(arm_.gripper.channel).stop_side = 0;
    const Eigen::Vector2d at = grip_point().head<2>();
    object.base_center_m = {at.x(), at.y(), arm_.geometry.table_z_m};
    object.place = Place::table;
    for (const auto& bin : scenario_.bins) {
        if (bin.contains(at)) {
            object.place = Place::bin;
            object.location = bin.name;
            return;
        }
    }
    for (const auto& area : scenario_.placement_areas) {
        if (const int slot = area.slot_at(at); slot >= 0) {
            object.place = Place::slot;
            object.location = area.name;
            object.slot = slot;
            return;
        }
    }
    if (scenario_.sorting_area.contains(at)) object.place = Place::sorting_area;
}

IrOutput World::sample_ir() {
    if (sensor_fault_ == SensorFault::stuck && last_ir_) return *last_ir_;
    const auto hit = cast_ray(sensor_ray(), arm_.geometry.table_z_m, objects_);
    const double distance = hit ? hit->distance_m : kFarDistanceM;
    const double sigma = sensor_fault_ == SensorFault::noisy ? kFaultNoiseV : kNoiseV;
    std::normal_distribution<double> noise(0.0, sigma);
    const double volts = std::max(0.0, sensor_.curve.volts_at(distance) + noise(rng_));
    last_ir_ = IrOutput{distance, volts, sensor_.adc.to_raw(volts)};
    return *last_ir_;
}

SimObject* World::find(int id) {
    const auto it = std::ranges::find(objects_, id, &SimObject::id);
    return it == objects_.end() ? nullptr : &*it;
}

// As a protractor on the arm reads them: from where the servos really are, through the unit's
// true calibration.
nlohmann::json World::joints_deg() const {
    const arm::JointVector q = servos_.joint_angles(arm_);
    nlohmann::json out = nlohmann::json::array();
    for (int i = 0; i < arm::kJointCount; ++i) out.push_back(q[i] / kDeg);
    return out;
}

nlohmann::json World::truth() const {
    nlohmann::json servos = nlohmann::json::array();
    for (int ch = 0; ch < kServoCount; ++ch) {
        const auto& s = servos_.servo(ch);
        servos.push_back({{"channel", ch}, {"position_us", s.position_us}, {"commanded_us", s.commanded_us},
                          {"moving", s.moving()}, {"current_ma", s.current_a() * 1000}});
    }
    nlohmann::json objects = nlohmann::json::array();
    for (const auto& o : objects_) {
        objects.push_back({{"id", o.id}, {"name", o.spec.name}, {"height_mm", o.spec.height_m * 1000},
                           {"width_mm", o.spec.width_m() * 1000}, {"place", to_string(o.place)},
                           {"location", o.location}, {"slot", o.slot}, {"position_mm", mm3(o.base_center_m)}});
    }
    return {{"time_s", time_s_},
            {"current_ma", current_a() * 1000},
            {"peak_current_ma", peak_current_a_ * 1000},
            {"servos", servos},
            {"joints_deg", joints_deg()},
            {"grip_point_mm", mm3(grip_point())},
            {"gripper_width_mm", gripper_width_m() * 1000},
            {"held", held_ ? nlohmann::json(*held_) : nlohmann::json(nullptr)},
            {"objects", objects},
            {"waiting_objects", feed_queue_.size()},
            {"sensor_distance_mm", last_ir_ ? last_ir_->distance_m * 1000 : 0.0}};
}

}  // namespace armd::sim
