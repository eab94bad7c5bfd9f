# The paper's sort modes as coroutine procedures on the device, measurement and jobs
# (docs/sorting.md).
find_package(Boost 1.81 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(armd_sorting STATIC
    baseline_calibration.cpp
    cancel_token.cpp
    carried_fate.cpp
    classifier.cpp
    config_fields.cpp
    continuous_jog.cpp
    destinations.cpp
    job.cpp
    job_recovery.cpp
    job_runner.cpp
    keep_out_section.cpp
    measurement.cpp
    motion_executor.cpp
    plan_runner.cpp
    sensor_reading.cpp
    sensor_sweep.cpp
    sort_cycle.cpp
    sort_mode.cpp
    sort_settings.cpp
    sorting_config.cpp
    sorting_service.cpp
    taught_poses.cpp)
target_link_libraries(armd_sorting
    PUBLIC armd_device armd_motion armd_store armd_sensor armd_arm armd_common armd_config_file armd_log
           Boost::headers nlohmann_json::nlohmann_json)
armd_warnings(armd_sorting)
