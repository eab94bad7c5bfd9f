# libFuzzer targets for the hostile-input surfaces (docs/fuzzing.md). Nothing here unless
# ARMD_FUZZ is ON and the compilers are clang: libFuzzer is clang's. `cmake --preset fuzz` sets
# both, and instruments every library with -fsanitize=fuzzer-no-link,address,undefined.
option(ARMD_FUZZ "Build the libFuzzer targets and their ctests (clang only)" OFF)
if(NOT ARMD_FUZZ)
    return()
endif()
if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(WARNING "ARMD_FUZZ needs clang (cmake --preset fuzz); the fuzz targets are skipped")
    return()
endif()

set(ARMD_FUZZ_SECONDS 20 CACHE STRING
    "Fuzzing time per target in the ctest runs; the environment variable of the same name wins")

add_custom_target(armd_fuzzers)

# armd_fuzzer(NAME SOURCE LIBRARIES...): the fuzzer binary, and a ctest (label fuzz) that replays
# fuzz/corpus/NAME and fuzz/regressions/NAME, then fuzzes for ARMD_FUZZ_SECONDS.
function(armd_fuzzer name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    armd_warnings(${name})
    add_dependencies(armd_fuzzers ${name})
    add_test(NAME fuzz.${name}
             COMMAND ${CMAKE_COMMAND}
                     -DFUZZER=$<TARGET_FILE:${name}>
                     -DNAME=${name}
                     -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
                     -DSECONDS=${ARMD_FUZZ_SECONDS}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endfunction()

armd_fuzzer(fuzz_fw_line fw_line_fuzzer.cpp armd_fw_core)
armd_fuzzer(fuzz_device_line device_line_fuzzer.cpp armd_device_codec)
armd_fuzzer(fuzz_path_resolver path_resolver_fuzzer.cpp armd_api)
armd_fuzzer(fuzz_request_body request_body_fuzzer.cpp armd_api)
armd_fuzzer(fuzz_domain_body domain_body_fuzzer.cpp armd_routes)
# The config the appliance ships with; the fuzzer loads a scratch copy of it.
target_compile_definitions(fuzz_domain_body PRIVATE ARMD_FUZZ_CONFIG="${PROJECT_SOURCE_DIR}/config/al5d.json")
