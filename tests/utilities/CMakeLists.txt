# fvpDictionary and checkCase on tutorial cases (the bad-input cases of both are in badInput/).
add_test(NAME utilities.checkCaseGeometry
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkCaseGeometry.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(utilities.checkCaseGeometry PROPERTIES LABELS utilities TIMEOUT 120
    REQUIRED_FILES "$<TARGET_FILE:checkCase>;$<TARGET_FILE:fvpDictionary>;$<TARGET_FILE:particleGen>")
