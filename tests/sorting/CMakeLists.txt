# Pure parts (config, measurement, classification) and the full stack: armsim's firmware core and
# world behind a real pty, the Device, motion, SQLite in a temporary directory, the service.
add_library(armd_sorting_stack STATIC stack_fixture.cpp)
target_link_libraries(armd_sorting_stack PUBLIC armd_sorting armd_sim GTest::gtest)
# Other suites build on the stack too (tests/programs).
target_include_directories(armd_sorting_stack PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(armd_sorting_stack PUBLIC
    ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
    ARMD_TEST_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
armd_warnings(armd_sorting_stack)

add_executable(armd_sorting_tests
    carried_fate_test.cpp
    config_test.cpp
    layout_test.cpp
    measurement_test.cpp
    job_control_test.cpp
    sorting_modes_test.cpp)
target_link_libraries(armd_sorting_tests PRIVATE armd_sorting_stack GTest::gtest_main)
armd_warnings(armd_sorting_tests)
gtest_discover_tests(armd_sorting_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sorting RUN_SERIAL TRUE)

# Faults under a running job (docs/reliability.md): link pulled, board reset, line noise.
add_executable(armd_job_fault_tests job_faults_test.cpp)
target_link_libraries(armd_job_fault_tests PRIVATE armd_sorting_stack GTest::gtest_main)
armd_warnings(armd_job_fault_tests)
gtest_discover_tests(armd_job_fault_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS faults RUN_SERIAL TRUE)
