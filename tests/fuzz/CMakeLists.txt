# libFuzzer targets (docs/testing.md, "Fuzzing"); built with -DOPENFVP_FUZZ=ON (clang).
if(NOT OPENFVP_FUZZ)
    return()
endif()

foreach(target fuzzDictionary fuzzStateReader makeStateSeeds)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE OpenFVP::coupling openfvp_warnings)
    target_compile_definitions(${target} PRIVATE OPENFVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
foreach(target fuzzDictionary fuzzStateReader)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Every input that once made a target fail (tests/fuzz/regressions/<target>/) must now pass,
# and so must the seed corpus: a quick replay, no mutation (-runs=0 executes each file once).
set(fuzz_dictionary_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/fuzzDictionary)
set(fuzz_state_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/fuzzStateReader)
add_test(NAME fuzz.seeds.generate
    COMMAND ${CMAKE_COMMAND} -E env OPENFVP_MAKE_STATE_SEEDS=$<TARGET_FILE:makeStateSeeds>
            ${CMAKE_CURRENT_SOURCE_DIR}/makeSeeds.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set_tests_properties(fuzz.seeds.generate PROPERTIES LABELS fuzz FIXTURES_SETUP fuzzSeeds)
foreach(target fuzzDictionary fuzzStateReader)
    add_test(NAME fuzz.${target}.replay
        COMMAND ${target} -runs=0 ${CMAKE_CURRENT_BINARY_DIR}/seeds/${target}
                ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(fuzz.${target}.replay PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzzSeeds
        TIMEOUT 300)
endforeach()
