find_package(nlohmann_json 3.10 REQUIRED)

add_executable(armd
    main.cpp
    cli_args.cpp
    arm_cli.cpp
    fk_ik_commands.cpp
    statics_command.cpp
    workspace_command.cpp
    doctor_command.cpp
    firmware_command.cpp
    serve_command.cpp serve_options.cpp token_command.cpp page_address.cpp app_config.cpp appliance.cpp appliance_shutdown.cpp
    program_command.cpp http_client.cpp
    fleet_command.cpp)
target_link_libraries(armd PRIVATE armd_arm armd_common armd_resource_path nlohmann_json::nlohmann_json armd_routes armd_mqtt armd_fleet armd_sim armd_flash armd_doctor)
target_compile_definitions(armd PRIVATE
    ARMD_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/al5d.json"
    ARMD_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/config/scenarios/default.json"
    ARMD_DEFAULT_WEB_ROOT="${PROJECT_SOURCE_DIR}/web/dist"
    ARMD_DEFAULT_FIRMWARE_HEX="${ARMFW_HEX}")
armd_warnings(armd)
