# The API contract (docs/rest.md): the served OpenAPI document passes swagger-parser, and every
# answer and WebSocket message of the integration tests (tests/app) validates against it with
# ajv. The app tests record into the log (ARMD_CONTRACT_LOG) between the reset and the check,
# ordered by fixtures; `ctest -L contract` pulls the app tests in as the check's setup.
if(TARGET armd)
    find_program(ARMD_NODE node REQUIRED)
    set(contract_log ${ARMD_CONTRACT_LOG})
    get_filename_component(contract_dir ${contract_log} DIRECTORY)
    file(MAKE_DIRECTORY ${contract_dir})
    set(contract_env "ARMD_BIN=$<TARGET_FILE:armd>;ARMD_WEB_ROOT=${CMAKE_SOURCE_DIR}/web;ARMD_CONTRACT_LOG=${contract_log}")

    add_test(NAME contract.openapi COMMAND ${ARMD_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/openapi.test.mjs)
    set_tests_properties(contract.openapi PROPERTIES LABELS contract TIMEOUT 120 ENVIRONMENT "${contract_env}")

    add_test(NAME contract.reset-log COMMAND ${CMAKE_COMMAND} -E rm -f ${contract_log})
    set_tests_properties(contract.reset-log PROPERTIES LABELS contract FIXTURES_SETUP contract_log)

    add_test(NAME contract.exchanges COMMAND ${ARMD_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/exchanges.test.mjs)
    set_tests_properties(contract.exchanges PROPERTIES
        LABELS contract
        FIXTURES_REQUIRED "contract_log;contract_exchanges"
        TIMEOUT 180
        ENVIRONMENT "${contract_env}")
endif()
