# Programs the operator teaches, checks and replays (docs/programs.md): the file format, the
# check against the arm, a run under the arm's claim. Above sorting: a run's sort cycle is a job.
find_package(Boost 1.81 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(armd_programs STATIC
    program.cpp
    program_check.cpp
    program_run.cpp
    program_service.cpp
    step_plan.cpp)
target_link_libraries(armd_programs PUBLIC armd_sorting armd_motion armd_store armd_arm armd_common nlohmann_json::nlohmann_json
    PRIVATE armd_log)
armd_warnings(armd_programs)
