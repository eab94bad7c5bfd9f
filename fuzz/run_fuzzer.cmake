# One fuzz target's ctest: every seed and regression input is run first (a crash there fails at
# once), then libFuzzer mutates for SECONDS (or $ENV{ARMD_FUZZ_SECONDS}). New inputs go to the
# build tree, never into the source corpus; crashers land in WORK_DIR/artifacts/NAME/.
set(seconds ${SECONDS})
if(DEFINED ENV{ARMD_FUZZ_SECONDS})
    set(seconds $ENV{ARMD_FUZZ_SECONDS})
endif()

set(found ${WORK_DIR}/found/${NAME})
set(artifacts ${WORK_DIR}/artifacts/${NAME})
file(MAKE_DIRECTORY ${found} ${artifacts})
# The first directory receives what the run discovers; the others are only read.
set(corpora ${found})
foreach(dir ${SOURCE_DIR}/corpus/${NAME} ${SOURCE_DIR}/regressions/${NAME})
    if(IS_DIRECTORY ${dir})
        list(APPEND corpora ${dir})
    endif()
endforeach()
set(options -max_total_time=${seconds} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
            -artifact_prefix=${artifacts}/)
if(EXISTS ${SOURCE_DIR}/dict/${NAME}.dict)
    list(APPEND options -dict=${SOURCE_DIR}/dict/${NAME}.dict)
endif()

execute_process(COMMAND ${FUZZER} ${options} ${corpora} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "${NAME} failed (${status}); the input that did it is in ${artifacts}/ "
                        "and reproduces with: ${FUZZER} <file>")
endif()
