add_executable(bench_store bench_store.cpp)
target_link_libraries(bench_store PRIVATE armd_store)
armd_warnings(bench_store)
