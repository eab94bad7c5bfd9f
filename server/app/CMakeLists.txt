find_package(nlohmann_json 3.10 REQUIRED)

add_executable(armd
    main.cpp
    cli_args.cpp
    arm_cli.cpp
    fk_ik_commands.cpp
    statics_command.cpp
    workspace_command.cpp)
target_link_libraries(armd PRIVATE armd_arm armd_common nlohmann_json::nlohmann_json)
target_compile_definitions(armd PRIVATE
    ARMD_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/al5d.json")
armd_warnings(armd)
