if(NOT TARGET armd_arm_kdl_reference)
    return()   # the KDL reference model lives with the arm tests
endif()
add_executable(bench_arm bench_arm.cpp)
target_link_libraries(bench_arm PRIVATE armd_arm armd_arm_kdl_reference benchmark::benchmark)
target_compile_definitions(bench_arm PRIVATE
    ARMD_CONFIG_FILE="${PROJECT_SOURCE_DIR}/config/al5d.json")
armd_warnings(bench_arm)
