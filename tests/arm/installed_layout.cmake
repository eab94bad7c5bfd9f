# An installed armd (PREFIX/bin/armd) reads PREFIX/config/al5d.json, not the checkout it was built
# from: the installed copy here has a longer tool, and fk must reach by exactly that much further.
set(prefix ${WORK_DIR}/installed)
file(REMOVE_RECURSE ${prefix})
file(MAKE_DIRECTORY ${prefix}/bin ${prefix}/config)
file(COPY ${ARMD} DESTINATION ${prefix}/bin)
file(READ ${SOURCE_DIR}/config/al5d.json config)
string(REPLACE "\"tool_mm\": 84.5" "\"tool_mm\": 100.0" config "${config}")
file(WRITE ${prefix}/config/al5d.json "${config}")
execute_process(COMMAND ${prefix}/bin/armd fk 0 0 0 0 0 --json WORKING_DIRECTORY ${WORK_DIR}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE ${prefix})
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "installed armd fk: exit status ${rc}\n${out}${err}")
endif()
if(NOT out MATCHES "\"x_mm\": 433\\.37")
    message(FATAL_ERROR "installed armd did not read its own config/al5d.json:\n${out}")
endif()
