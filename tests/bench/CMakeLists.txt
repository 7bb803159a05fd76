# The benchmark scripts of bench/ on tiny runs (the measurements themselves are run by hand:
# docs/performance.md, docs/speed-accuracy.md).
add_test(NAME bench.speedAccuracySmoke
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/speedAccuracySmoke.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(bench.speedAccuracySmoke PROPERTIES LABELS bench TIMEOUT 300
    ENVIRONMENT "OMP_NUM_THREADS=1;OPENFVP_VALIDATION=${PROJECT_SOURCE_DIR}/../shared/validation"
    REQUIRED_FILES "$<TARGET_FILE:fvpFlow>;$<TARGET_FILE:fvpDemFlow>;$<TARGET_FILE:particleGen>")
