# `kill -9` of armd during sorting (issue #8): armsim and armd as child processes, the history
# file read directly with SQLite after every kill.
find_package(Boost 1.81 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)

add_executable(armd_reliability_tests
    child_process.cpp
    processes.cpp
    history.cpp
    reconcile.cpp
    crash_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/app/client.cpp)
target_link_libraries(armd_reliability_tests PRIVATE
    GTest::gtest_main Boost::headers nlohmann_json::nlohmann_json SQLite::SQLite3 Threads::Threads)
target_compile_definitions(armd_reliability_tests PRIVATE
    ARMD_BINARY="$<TARGET_FILE:armd>"
    ARMSIM_BINARY="$<TARGET_FILE:armsim>"
    ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
    ARMD_RELIABILITY_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(armd_reliability_tests armd armsim)
armd_warnings(armd_reliability_tests)
gtest_discover_tests(armd_reliability_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS reliability RUN_SERIAL TRUE TIMEOUT 300)
