# Programs: the file format and the check (pure), and runs on the whole stack (tests/sorting's
# Stack: the simulated arm behind a pty, the Device, SQLite, the services).
add_executable(armd_program_tests
    program_format_test.cpp
    program_check_test.cpp)
target_link_libraries(armd_program_tests PRIVATE armd_programs GTest::gtest_main)
target_compile_definitions(armd_program_tests PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
armd_warnings(armd_program_tests)
gtest_discover_tests(armd_program_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS programs)

add_executable(armd_program_run_tests program_run_test.cpp)
target_link_libraries(armd_program_run_tests PRIVATE armd_programs armd_sorting_stack GTest::gtest_main)
armd_warnings(armd_program_run_tests)
gtest_discover_tests(armd_program_run_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "programs" RUN_SERIAL TRUE)
