find_package(nlohmann_json 3 REQUIRED)

add_library(armd_sensor
    adc.cpp
    curve_fit.cpp
    ir_curve.cpp
    sensor_config.cpp)
target_link_libraries(armd_sensor PUBLIC armd_common nlohmann_json::nlohmann_json)
armd_warnings(armd_sensor)
