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

# armd_soak: issue 8's soak load, 200 viewers, an operator jogging and sort jobs for 10 minutes.
add_executable(armd_soak soak.cpp soak_operator.cpp soak_sorting.cpp soak_sampler.cpp soak_viewers.cpp
    http_client.cpp ws_clients.cpp armd_process.cpp)
target_link_libraries(armd_soak PRIVATE Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(armd_soak PRIVATE
    ARMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARMD_BINARY="$<TARGET_FILE:armd>")
add_dependencies(armd_soak armd)
armd_warnings(armd_soak)

# bench_csv_export: GET /api/objects.csv of a million rows, armd's memory growth and the rate.
add_executable(bench_csv_export bench_csv_export.cpp armd_process.cpp)
target_link_libraries(bench_csv_export PRIVATE armd_store Boost::headers Threads::Threads)
target_compile_definitions(bench_csv_export PRIVATE
    ARMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARMD_BINARY="$<TARGET_FILE:armd>")
add_dependencies(bench_csv_export armd)
armd_warnings(bench_csv_export)

# bench_flood: issue 15's connection flood from ten loopback addresses while an operator jogs and
# presses the emergency stop, and a reloaded page stops the arm too.
add_executable(bench_flood bench_flood.cpp http_client.cpp ws_clients.cpp armd_process.cpp)
target_link_libraries(bench_flood PRIVATE Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(bench_flood PRIVATE
    ARMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARMD_BINARY="$<TARGET_FILE:armd>")
add_dependencies(bench_flood armd)
armd_warnings(bench_flood)
# The smoke run: a scaled-down flood, still from several addresses and more than the old limit
# (256, at which every newcomer got 503) from one, well under a minute on 2 cores.
add_test(NAME bench.flood_smoke
    COMMAND bench_flood --idle 560 --peers 2 --slowloris 60 --ws-silent 20 --ws-flood 4 --rounds 20 --warmup-s 2)
set_tests_properties(bench.flood_smoke PROPERTIES LABELS bench TIMEOUT 120 RUN_SERIAL TRUE)

# bench_history_load: the e-stop, jog and status while the history is exported and summarised,
# and statistics over a million rows. Its smoke run (a small history, label bench) keeps it working.
add_executable(bench_history_load bench_history_load.cpp armd_process.cpp http_client.cpp)
target_link_libraries(bench_history_load PRIVATE armd_store Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(bench_history_load PRIVATE
    ARMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARMD_BINARY="$<TARGET_FILE:armd>")
add_dependencies(bench_history_load armd)
armd_warnings(bench_history_load)
add_test(NAME bench.history_load.smoke COMMAND bench_history_load --smoke)
set_tests_properties(bench.history_load.smoke PROPERTIES LABELS bench TIMEOUT 60 RUN_SERIAL TRUE)
