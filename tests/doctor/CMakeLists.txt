# armd doctor's checks against armsim's board through a real pty.
add_executable(armd_doctor_tests board_checks_test.cpp)
target_link_libraries(armd_doctor_tests PRIVATE armd_doctor armd_sim GTest::gtest_main)
target_compile_definitions(armd_doctor_tests PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
armd_warnings(armd_doctor_tests)
gtest_discover_tests(armd_doctor_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS doctor)
