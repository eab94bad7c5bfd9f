add_executable(armd_device_tests
    board_url_test.cpp
    codec_test.cpp
    move_command_test.cpp
    publisher_test.cpp
    ssc32u_link_test.cpp
    link_test.cpp)
target_link_libraries(armd_device_tests PRIVATE armd_device armd_sim GTest::gtest_main)
target_compile_definitions(armd_device_tests PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
armd_warnings(armd_device_tests)
gtest_discover_tests(armd_device_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS device)

# The same link suite against the real firmware image in simavr, at real time.
if(DEFINED ARMFW_ELF)
    add_executable(armd_device_avr_tests link_avr_test.cpp)
    target_link_libraries(armd_device_avr_tests PRIVATE armd_device armd_sim GTest::gtest_main)
    target_compile_definitions(armd_device_avr_tests PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
                                                            ARMFW_ELF="${ARMFW_ELF}")
    add_dependencies(armd_device_avr_tests armfw)
    armd_warnings(armd_device_avr_tests)
    # Serial: the link's silence timeout (board lines expected within 600 ms) would see a dead board.
    armd_discover_simavr_tests(armd_device_avr_tests "device;sim")
endif()
