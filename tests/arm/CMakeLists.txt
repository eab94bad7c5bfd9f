find_package(orocos_kdl REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# The arm model rebuilt in Orocos KDL from the same D-H table and masses: the independent
# reference the tests and bench/arm compare against.
add_library(armd_arm_kdl_reference STATIC kdl_reference.cpp)
target_include_directories(armd_arm_kdl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(armd_arm_kdl_reference SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(armd_arm_kdl_reference PUBLIC armd_arm ${orocos_kdl_LIBRARIES})
armd_warnings(armd_arm_kdl_reference)

add_executable(armd_arm_tests
    test_config.cpp
    test_calibration_supply.cpp
    test_forward_kinematics.cpp
    test_inverse_kinematics.cpp
    test_statics.cpp
    test_workspace.cpp
    test_support.cpp)
target_link_libraries(armd_arm_tests PRIVATE armd_arm armd_arm_kdl_reference
    nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(armd_arm_tests PRIVATE
    ARMD_CONFIG_FILE="${PROJECT_SOURCE_DIR}/config/al5d.json")
armd_warnings(armd_arm_tests)
gtest_discover_tests(armd_arm_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS arm)

# The armd command line: exit status and output of real invocations.
function(armd_cli_test name expect_rc regex)
    add_test(NAME arm.cli.${name}
        COMMAND ${CMAKE_COMMAND} -DEXPECT_RC=${expect_rc} -DEXPECT_REGEX=${regex}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake -- $<TARGET_FILE:armd> ${ARGN})
    set_tests_properties(arm.cli.${name} PROPERTIES LABELS arm)
endfunction()

if(TARGET armd)
    armd_cli_test(help 0 "fk.*ik.*statics.*workspace" --help)
    armd_cli_test(no_subcommand 2 "usage: armd" )
    armd_cli_test(unknown_subcommand 2 "unknown subcommand" frobnicate)
    armd_cli_test(fk_text 0 "grip: x 271.825  y 0.000  z 213.360 mm" fk 0 90 -90 0 0)
    armd_cli_test(fk_json 0 "\"x_mm\": 417.875" fk 0 0 0 0 0 --json)
    armd_cli_test(fk_bad_count 2 "fk needs 5 joint angles" fk 0 90 -90)
    armd_cli_test(fk_bad_number 2 "'abc' is not a number" fk 0 90 abc 0 0)
    armd_cli_test(ik_text 0 "\\* facing   elbow up" ik 200 0 100 -90 0)
    armd_cli_test(ik_json 0 "\"chosen\": 0" ik 200 0 100 -90 0 --json)
    armd_cli_test(ik_out_of_reach 1 "out_of_reach" ik 900 0 100 0 --json)
    armd_cli_test(ik_below_table 1 "below the work surface" ik 200 0 -10 0)
    armd_cli_test(ik_joint_limit 1 "joint_limit" ik -200 0 100 -90 0 --json)
    armd_cli_test(statics_stretched 0 "shoulder +21.427" statics --payload 300 --stretched)
    armd_cli_test(statics_json 0 "\"torque_kgcm\": 8.890" statics --json)
    armd_cli_test(statics_both_poses 2 "either --stretched or --angles" statics --stretched --angles 0 90 -90 0 0)
    armd_cli_test(workspace_json 0 "\"kept\"" workspace --samples 2000 --json)
    armd_cli_test(workspace_bad_samples 2 "--samples must be" workspace --samples -5)
    armd_cli_test(bad_config 1 "cannot read config file" fk 0 0 0 0 0 --config /nonexistent.json)
    armd_cli_test(unknown_option 2 "unknown option --frobnicate" fk 0 0 0 0 0 --frobnicate)
    add_test(NAME arm.cli.installed_layout
        COMMAND ${CMAKE_COMMAND} -DARMD=$<TARGET_FILE:armd> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_layout.cmake)
    set_tests_properties(arm.cli.installed_layout PROPERTIES LABELS arm)
endif()
