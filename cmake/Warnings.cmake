# Every target of ours calls armd_warnings(); third-party headers come in as SYSTEM so their
# warnings are not ours.
function(armd_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
    # GCC 12 misreads Asio's awaitable frame allocator as a new/delete mismatch (GCC bug 109224)
    # in any file with a coroutine, which is most of the server and its tests.
    target_compile_options(${target} PRIVATE $<$<AND:$<CXX_COMPILER_ID:GNU>,$<COMPILE_LANGUAGE:CXX>>:-Wno-mismatched-new-delete>)
    if(ARMD_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()
