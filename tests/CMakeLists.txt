find_package(GTest REQUIRED)
include(GoogleTest)

# The app tests record every exchange here; the contract suite validates them (tests/contract).
set(ARMD_CONTRACT_LOG ${CMAKE_BINARY_DIR}/artifacts/contract/exchanges.jsonl)

# One suite per component, in data-flow order.
set(ARMD_TEST_SUITES common arm sensor firmware device sim motion store sorting api app contract browser reliability)
foreach(suite IN LISTS ARMD_TEST_SUITES)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
        add_subdirectory(${suite})
    endif()
endforeach()
