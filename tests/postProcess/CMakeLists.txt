# fvpPostProcess and centroidProbe on short runs (label postProcess).
add_test(NAME postProcess.matchesRun COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/postProcessMatchesRun.sh)
set_tests_properties(postProcess.matchesRun PROPERTIES LABELS postProcess TIMEOUT 300
    ENVIRONMENT "PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")
