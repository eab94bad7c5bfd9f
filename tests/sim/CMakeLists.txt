add_executable(armd_sim_tests
    layout_test.cpp
    scenario_test.cpp
    unit_test.cpp
    line_speed_test.cpp
    pty_port_test.cpp
    world_test.cpp
    core_board_test.cpp
    ssc32u_board_test.cpp
    armsim_options_test.cpp
    ${PROJECT_SOURCE_DIR}/sim/armsim_options.cpp)
target_link_libraries(armd_sim_tests PRIVATE armd_sim armd_device_codec GTest::gtest_main)
target_compile_definitions(armd_sim_tests PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
armd_warnings(armd_sim_tests)
gtest_discover_tests(armd_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim)
