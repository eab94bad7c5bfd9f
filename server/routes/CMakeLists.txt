# The domain routes and WebSocket topics of docs/rest.md: HTTP/WS translated to calls on the
# device, motion, sorting and store (docs/server.md).
find_package(Boost 1.81 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(armd_routes STATIC
    arm_routes.cpp
    body.cpp
    connection_routes.cpp
    domain_json.cpp
    domain_schemas.cpp
    estop_routes.cpp
    firmware_routes.cpp
    calibration_routes.cpp
    sensor_calibration_routes.cpp
    history_query.cpp
    history_routes.cpp
    http_errors.cpp
    job_routes.cpp
    jog_routes.cpp
    keep_out_routes.cpp
    metrics_feed.cpp
    mode_routes.cpp
    move_routes.cpp
    pose_routes.cpp
    program_json.cpp
    program_routes.cpp
    routes.cpp
    sim_routes.cpp
    status_routes.cpp
    topics.cpp)
target_link_libraries(armd_routes
    PUBLIC armd_api armd_programs armd_sorting armd_calibration armd_flash armd_doctor armd_device armd_motion armd_store armd_sensor armd_arm
           armd_common armd_time_text armd_log Boost::headers nlohmann_json::nlohmann_json)
armd_warnings(armd_routes)
