# The servos' and the sensor's calibration: the fits and the config sections, alone (the guided
# procedures against varied simulated units are in tests/app).
add_executable(armd_calibration_tests servo_fit_test.cpp calibration_section_test.cpp sensor_calibration_section_test.cpp)
target_link_libraries(armd_calibration_tests PRIVATE armd_calibration armd_config_file GTest::gtest_main)
target_compile_definitions(armd_calibration_tests PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
armd_warnings(armd_calibration_tests)
gtest_discover_tests(armd_calibration_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS calibration)
