# bench_server: armd serve --sim against wrk, nginx and its own WebSocket and HTTP clients.
find_package(Boost 1.81 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(bench_server bench_server.cpp armd_process.cpp http_rate.cpp ws_clients.cpp jog_latency.cpp)
target_link_libraries(bench_server PRIVATE Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(bench_server PRIVATE
    ARMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARMD_BINARY="$<TARGET_FILE:armd>")
add_dependencies(bench_server armd)
armd_warnings(bench_server)
