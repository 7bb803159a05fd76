# Sanitizer and fuzzing builds (docs/testing.md).
#
#   -DOPENFVP_SANITIZE=address,undefined   instrument every target (libraries, applications,
#                                          tests) with these sanitizers
#   -DOPENFVP_FUZZ=ON                      also build the libFuzzer targets in tests/fuzz (clang
#                                          only; implies OPENFVP_SANITIZE=address,undefined
#                                          when it is empty)
#
# The flags apply to the whole build, not per target: a sanitized library loaded by an
# uninstrumented executable would miss the runtime. UBSan does not recover, so any report ends
# the process with an error and fails its test.

set(OPENFVP_SANITIZE "" CACHE STRING
    "Sanitizers for every target, as for -fsanitize= (e.g. address,undefined); empty: none")
option(OPENFVP_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)

if(OPENFVP_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "OPENFVP_FUZZ needs clang (libFuzzer): configure with "
                            "-DCMAKE_CXX_COMPILER=clang++ (Debian packages clang, libclang-rt-14-dev)")
    endif()
    if(OPENFVP_SANITIZE STREQUAL "")
        set(OPENFVP_SANITIZE "address,undefined" CACHE STRING
            "Sanitizers for every target, as for -fsanitize= (e.g. address,undefined); empty: none"
            FORCE)
    endif()
endif()

if(NOT OPENFVP_SANITIZE STREQUAL "")
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang|GNU")
        message(FATAL_ERROR "OPENFVP_SANITIZE needs clang or gcc")
    endif()
    # Frame pointers and line tables make the reports readable at little cost in speed.
    set(openfvp_sanitize_flags -fsanitize=${OPENFVP_SANITIZE} -fno-sanitize-recover=all
        -fno-omit-frame-pointer)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        list(APPEND openfvp_sanitize_flags -gline-tables-only)
    else()
        list(APPEND openfvp_sanitize_flags -g1)
    endif()
    add_compile_options(${openfvp_sanitize_flags})
    add_link_options(-fsanitize=${OPENFVP_SANITIZE})
    message(STATUS "OpenFVP: sanitizers ${OPENFVP_SANITIZE}")
endif()

if(OPENFVP_FUZZ)
    # Coverage feedback for libFuzzer in every library; the fuzz executables add
    # -fsanitize=fuzzer (the libFuzzer main) themselves. Ordinary executables still run normally.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
