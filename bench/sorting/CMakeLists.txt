add_executable(bench_sorting bench_sorting.cpp)
target_link_libraries(bench_sorting PRIVATE armd_sorting armd_sim)
target_compile_definitions(bench_sorting PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
armd_warnings(bench_sorting)
