# Every target of ours calls armd_warnings(); third-party headers come in as SYSTEM so their
# warnings are not ours.
function(armd_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
    if(ARMD_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()
