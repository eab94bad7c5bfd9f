# Prints the planned sort-cycle time: power-aware against one-at-a-time and the speed-only bound.
add_executable(bench_motion sort_cycle_bench.cpp)
target_link_libraries(bench_motion PRIVATE armd_motion)
target_compile_definitions(bench_motion PRIVATE
    ARMD_CONFIG_FILE="${PROJECT_SOURCE_DIR}/config/al5d.json")
armd_warnings(bench_motion)

# Prints what the keep-out guard costs the sort cycle and how long a 200-step check takes.
add_executable(bench_keep_out keep_out_bench.cpp)
target_link_libraries(bench_keep_out PRIVATE armd_motion)
target_compile_definitions(bench_keep_out PRIVATE
    ARMD_CONFIG_FILE="${PROJECT_SOURCE_DIR}/config/al5d.json")
armd_warnings(bench_keep_out)
