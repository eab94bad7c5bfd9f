if(NOT ARMD_BENCH)
    return()
endif()
find_package(benchmark REQUIRED)
# The benches' shared helpers (bench_must.hpp).
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

set(ARMD_BENCHES arm device motion programs store sorting api mqtt)
foreach(bench IN LISTS ARMD_BENCHES)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bench}/CMakeLists.txt)
        message(FATAL_ERROR "bench '${bench}' is listed in bench/CMakeLists.txt but bench/${bench}/CMakeLists.txt does not exist")
    endif()
    add_subdirectory(${bench})
endforeach()
