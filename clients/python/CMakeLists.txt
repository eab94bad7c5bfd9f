# The Python client's tests: standard library only, against a real `armd serve --sim` each run
# starts for itself (docs/python-client.md).
find_package(Python3 3.11 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND OR NOT TARGET armd)
    message(STATUS "python client tests: off (no Python 3.11 or no armd target)")
    return()
endif()
add_test(NAME python.client
         COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/tests -v)
set_tests_properties(python.client PROPERTIES
    LABELS python
    TIMEOUT 300
    ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;PYTHONDONTWRITEBYTECODE=1")
