# The plant view without a broker: the model from messages, its JSON and table, the pacing of its
# outputs (docs/fleet.md "Plant view"). Against a real broker and cells: tests/mqtt/plant_view_test.cpp.
add_executable(armd_fleet_tests fleet_view_test.cpp fleet_output_test.cpp snapshot_pacer_test.cpp)
target_link_libraries(armd_fleet_tests PRIVATE armd_fleet GTest::gtest_main)
armd_warnings(armd_fleet_tests)
gtest_discover_tests(armd_fleet_tests PROPERTIES LABELS fleet)
