find_package(GTest REQUIRED)
include(GoogleTest)

# The simavr suites: each test with several labels, and alone on the machine (RUN_SERIAL: simavr
# keeps board time level with the wall clock only with a core to itself; beside another test it
# falls behind, and timeouts counted in wall time see a dead board). gtest_discover_tests
# flattens a list among its PROPERTIES (LABELS "device;sim" gave the label device and a property
# named sim), so the labels are set once the tests are found.
function(armd_discover_simavr_tests target labels)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_LIST ${target}_found)
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
    file(WRITE ${script} "set_tests_properties(\${${target}_found} PROPERTIES LABELS \"${labels}\" RUN_SERIAL TRUE)\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

# The app tests record every exchange here; the contract suite validates them (tests/contract).
set(ARMD_CONTRACT_LOG ${CMAKE_BINARY_DIR}/artifacts/contract/exchanges.jsonl)

# One suite per component, in data-flow order. server/common has no suite of its own: its log
# lines are checked in api (test_units.cpp), resource_path by arm's installed-layout test.
set(ARMD_TEST_SUITES arm sensor firmware device flash doctor calibration sim motion store sorting programs api app mqtt fleet contract browser reliability)
foreach(suite IN LISTS ARMD_TEST_SUITES)
    # A listed suite that is missing would otherwise vanish from every run without a word.
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
        message(FATAL_ERROR "test suite '${suite}' is listed in tests/CMakeLists.txt but tests/${suite}/CMakeLists.txt does not exist")
    endif()
    add_subdirectory(${suite})
endforeach()
