# `armd serve --sim` as a child process, driven over real sockets (docs/server.md).
find_package(Boost 1.81 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Debian's prometheus package; a missing one fails the metrics lint test, which says so.
find_program(ARMD_PROMTOOL promtool)

# The child process and its clients, shared with the suites that run cells (tests/mqtt).
add_library(armd_app_test_support STATIC client.cpp command_output.cpp serve_process.cpp)
target_include_directories(armd_app_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(armd_app_test_support PUBLIC GTest::gtest Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(armd_app_test_support PRIVATE
    ARMD_BINARY="$<TARGET_FILE:armd>"
    ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
armd_warnings(armd_app_test_support)

add_executable(armd_app_tests
    routes_test.cpp
    auth_test.cpp
    motion_test.cpp
    keep_out_test.cpp
    job_test.cpp
    reconnect_test.cpp
    token_test.cpp
    csv_export_test.cpp
    firmware_test.cpp
    servo_operator.cpp
    servo_calibration_test.cpp
    commissioning_test.cpp
    doctor_cli_test.cpp
    program_cli_test.cpp
    program_test.cpp
    metrics_test.cpp)
target_link_libraries(armd_app_tests PRIVATE armd_app_test_support armd_store armd_sim GTest::gtest_main Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(armd_app_tests PRIVATE
    ARMD_BINARY="$<TARGET_FILE:armd>"
    ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
    ARMD_PROMTOOL="${ARMD_PROMTOOL}")
add_dependencies(armd_app_tests armd)
armd_warnings(armd_app_tests)
# Each exchange goes to the contract log, checked by contract.exchanges after the whole suite.
gtest_discover_tests(armd_app_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app RUN_SERIAL TRUE
    ENVIRONMENT "ARMD_CONTRACT_LOG=${ARMD_CONTRACT_LOG}"
    FIXTURES_SETUP contract_exchanges FIXTURES_REQUIRED contract_log)
