find_package(nlohmann_json 3 REQUIRED)

# Commissioning a real arm: the servos' guided calibration, the IR sensor's sweep, and where
# both are kept.
add_library(armd_calibration
    calibration_section.cpp
    reference_poses.cpp
    sensor_calibration_section.cpp
    sensor_calibrator.cpp
    servo_calibrator.cpp
    servo_fit.cpp)
target_link_libraries(armd_calibration
    PUBLIC armd_arm armd_device armd_sensor armd_sorting armd_common armd_time_text nlohmann_json::nlohmann_json
    PRIVATE armd_config_file)
armd_warnings(armd_calibration)
