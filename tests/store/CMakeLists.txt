add_executable(armd_store_tests
    carried_test.cpp
    cell_statistics_test.cpp
    csv_test.cpp
    history_reader_test.cpp
    jobs_test.cpp
    migrations_test.cpp
    objects_test.cpp
    outbox_test.cpp
    query_test.cpp
    statistics_test.cpp
    store_fixture.cpp
    wal_test.cpp)
target_link_libraries(armd_store_tests PRIVATE armd_store GTest::gtest_main)
armd_warnings(armd_store_tests)
gtest_discover_tests(armd_store_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS store)
