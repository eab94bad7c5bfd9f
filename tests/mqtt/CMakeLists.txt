# Publishing to a real broker: Debian's mosquitto started by the tests themselves on a free
# loopback port, with a password file and an ACL (tests/mqtt/broker.hpp), and `armd serve --sim`
# processes as cells (docs/fleet.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)

add_executable(armd_mqtt_unit_tests mqtt_config_test.cpp request_test.cpp)
target_link_libraries(armd_mqtt_unit_tests PRIVATE armd_mqtt GTest::gtest_main)
armd_warnings(armd_mqtt_unit_tests)
gtest_discover_tests(armd_mqtt_unit_tests PROPERTIES LABELS mqtt)

# The broker as a child process, shared with the MQTT bench (bench/mqtt).
add_library(armd_test_broker STATIC broker.cpp)
target_include_directories(armd_test_broker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
armd_warnings(armd_test_broker)

add_executable(armd_mqtt_tests subscriber.cpp cell_test.cpp fleet_test.cpp)
target_link_libraries(armd_mqtt_tests PRIVATE armd_test_broker armd_app_test_support PkgConfig::LIBMOSQUITTO GTest::gtest_main Threads::Threads)
add_dependencies(armd_mqtt_tests armd)
armd_warnings(armd_mqtt_tests)
gtest_discover_tests(armd_mqtt_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mqtt RUN_SERIAL TRUE)
# The plant view (`armd fleet`) against the broker and two cells.
target_sources(armd_mqtt_tests PRIVATE plant_view_test.cpp)
target_compile_definitions(armd_mqtt_tests PRIVATE ARMD_BINARY="$<TARGET_FILE:armd>")
target_compile_definitions(armd_mqtt_tests PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
