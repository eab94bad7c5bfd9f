# ARMD_VERSION: the project's version, and where the source is a git checkout, what
# `git describe` says of it (0.1.0+97b9f48-dirty), as of this configure. Without git or its
# history (the container build ignores .git) it is the project's version alone.
set(ARMD_VERSION ${PROJECT_VERSION})
find_package(Git QUIET)
if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --tags --always --dirty
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
        OUTPUT_VARIABLE armd_git_described OUTPUT_STRIP_TRAILING_WHITESPACE
        RESULT_VARIABLE armd_git_failed ERROR_QUIET)
    if(NOT armd_git_failed AND armd_git_described)
        set(ARMD_VERSION "${PROJECT_VERSION}+${armd_git_described}")
    endif()
endif()
set(ARMD_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
