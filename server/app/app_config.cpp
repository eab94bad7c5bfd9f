#include "app/app_config.hpp"

#include <fstream>

#include "arm/config_loader.hpp"
#include "arm/kinematics.hpp"

namespace armd::app {

using nlohmann::json;

namespace {

Error in_file(const std::filesystem::path& file, const Error& error) {
    return make_error(error.code, file.string() + ": " + error.message);
}

json point(const Eigen::Vector2d& p_m) { return {{"x_mm", p_m.x() * 1000}, {"y_mm", p_m.y() * 1000}}; }

json grip_rect(const AppConfig& c, const char* name, const arm::JointVector& q, double size_mm) {
    const Eigen::Vector3d p = arm::grip_frame(c.arm.geometry, q).translation();
    return {{"name", name}, {"x_mm", p.x() * 1000}, {"y_mm", p.y() * 1000}, {"width_mm", size_mm}, {"depth_mm", size_mm}};
}

}  // namespace

Result<AppConfig> load_app_config(const std::filesystem::path& file) {
    AppConfig config;
    auto arm = arm::load_arm_config(file);
    if (!arm) return in_file(file, arm.error());
    config.nominal_arm = *arm;
    std::ifstream in(file);
    const json document = json::parse(in, nullptr, false);
    if (document.is_discarded()) return make_error("config_syntax", file.string() + ": not JSON");
    auto servos = calibration::parse_servo_calibration(document, config.nominal_arm);
    if (!servos) return in_file(file, servos.error());
    config.servo_calibration = *servos;
    config.arm = calibration::calibrated_arm(config.nominal_arm, config.servo_calibration);
    auto sensor = sensor::sensor_model_from_config(document);
    if (!sensor) return in_file(file, sensor.error());
    config.nominal_sensor = *sensor;
    auto swept = calibration::parse_sensor_calibration(document);
    if (!swept) return in_file(file, swept.error());
    config.sensor_calibration = *swept;
    auto calibrated = calibration::calibrated_sensor(config.nominal_sensor, config.sensor_calibration);
    if (!calibrated) return in_file(file, calibrated.error());
    config.sensor = *calibrated;
    auto sorting = sorting::parse_sorting_config(document, config.arm);
    if (!sorting) return in_file(file, sorting.error());
    config.sorting = *sorting;
    auto motion = motion::make_motion_model(config.arm, {});
    if (!motion) return in_file(file, motion.error());
    config.motion = *motion;
    return config;
}

json layout_from_scenario(const sim::Scenario& s) {
    json sorting_area = point(s.sorting_area.center_m);
    sorting_area["name"] = "sorting area";
    sorting_area["radius_mm"] = s.sorting_area.radius_m * 1000;
    json bins = json::array();
    for (const auto& bin : s.bins) {
        json b = point(bin.center_m);
        b["name"] = bin.name;
        b["width_mm"] = bin.size_m.x() * 1000;
        b["depth_mm"] = bin.size_m.y() * 1000;
        bins.push_back(b);
    }
    json areas = json::array();
    for (const auto& area : s.placement_areas) {
        // The rectangle the slot grid covers, centred between its first and last slot.
        const Eigen::Vector2d last = area.slot_center(area.rows * area.cols - 1);
        json a = point((area.origin_m + last) / 2);
        a["name"] = area.name;
        a["width_mm"] = (std::abs(last.x() - area.origin_m.x()) + 2 * area.tolerance_m) * 1000;
        a["depth_mm"] = (std::abs(last.y() - area.origin_m.y()) + 2 * area.tolerance_m) * 1000;
        a["rows"] = area.rows;
        a["cols"] = area.cols;
        areas.push_back(a);
    }
    return {{"sorting_area", sorting_area}, {"bins", bins}, {"areas", areas}};
}

json layout_from_poses(const AppConfig& c) {
    const auto& p = c.sorting.poses;
    json sorting_area = grip_rect(c, "sorting area", p.measure.q, 60);
    sorting_area["radius_mm"] = 30;
    return {{"sorting_area", sorting_area},
            {"bins", {grip_rect(c, "left", p.bucket_left.q, 100), grip_rect(c, "right", p.bucket_right.q, 100)}},
            {"areas", {grip_rect(c, "short", p.area_short.slot0.q, 80), grip_rect(c, "tall", p.area_tall.slot0.q, 80)}}};
}

}  // namespace armd::app
