add_executable(armd_device_bench link_bench.cpp)
target_link_libraries(armd_device_bench PRIVATE armd_device armd_sim)
target_compile_definitions(armd_device_bench PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
armd_warnings(armd_device_bench)
