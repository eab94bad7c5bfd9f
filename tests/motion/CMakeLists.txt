add_executable(armd_motion_tests
    cartesian_path_test.cpp
    keep_out_test.cpp
    motion_support.cpp
    pick_place_test.cpp
    power_schedule_test.cpp
    timing_test.cpp)
target_link_libraries(armd_motion_tests PRIVATE armd_motion armd_device_codec GTest::gtest_main)
target_compile_definitions(armd_motion_tests PRIVATE
    ARMD_CONFIG_FILE="${PROJECT_SOURCE_DIR}/config/al5d.json")
armd_warnings(armd_motion_tests)
gtest_discover_tests(armd_motion_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS motion)
