add_executable(armd_device_tests
    codec_test.cpp
    move_command_test.cpp
    publisher_test.cpp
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
    # gtest_discover_tests flattens a list among its PROPERTIES (LABELS "device;sim" gave the
    # label device and a property named sim), so both labels are set once the tests are found.
    # RUN_SERIAL: simavr keeps board time level with the wall clock only with a core to itself;
    # beside another test it falls behind, and the link's silence timeout (board lines expected
    # within 600 ms) sees a dead board.
    gtest_discover_tests(armd_device_avr_tests DISCOVERY_TIMEOUT 60 TEST_LIST armd_device_avr_tests_found)
    set(labels_script ${CMAKE_CURRENT_BINARY_DIR}/armd_device_avr_tests_labels.cmake)
    file(WRITE ${labels_script} "set_tests_properties(\${armd_device_avr_tests_found} PROPERTIES LABELS \"device;sim\" RUN_SERIAL TRUE)\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_script})
endif()
