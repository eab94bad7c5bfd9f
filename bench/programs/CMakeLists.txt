# Prints how long checking a 200-step program takes (goal of issue 17: under 20 ms).
add_executable(bench_program_check program_check_bench.cpp)
target_link_libraries(bench_program_check PRIVATE armd_programs)
target_compile_definitions(bench_program_check PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
armd_warnings(bench_program_check)
