# One binary; the Beast client code lives in test_client.cpp only, so the test files compile fast.
find_package(OpenSSL 3 REQUIRED)
add_executable(armd_api_tests
    test_admission.cpp
    test_body_spec.cpp
    test_client.cpp
    test_server.cpp
    test_path_resolver.cpp
    test_units.cpp
    test_http.cpp
    test_security.cpp
    test_tls.cpp
    test_websocket.cpp
    tls_client.cpp)
target_link_libraries(armd_api_tests PRIVATE armd_api OpenSSL::SSL GTest::gtest_main Threads::Threads)
armd_warnings(armd_api_tests)
gtest_discover_tests(armd_api_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS api)
