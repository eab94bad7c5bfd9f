find_package(GTest REQUIRED)
include(GoogleTest)

# The app tests record every exchange here; the contract suite validates them (tests/contract).
set(ARMD_CONTRACT_LOG ${CMAKE_BINARY_DIR}/artifacts/contract/exchanges.jsonl)

# One suite per component, in data-flow order. server/common has no suite of its own: its log
# lines are checked in api (test_units.cpp), resource_path by arm's installed-layout test.
set(ARMD_TEST_SUITES arm sensor firmware device flash sim motion store sorting api app contract browser reliability)
foreach(suite IN LISTS ARMD_TEST_SUITES)
    # A listed suite that is missing would otherwise vanish from every run without a word.
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
        message(FATAL_ERROR "test suite '${suite}' is listed in tests/CMakeLists.txt but tests/${suite}/CMakeLists.txt does not exist")
    endif()
    add_subdirectory(${suite})
endforeach()
