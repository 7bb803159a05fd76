# fvpDictionary and checkCase on tutorial cases (the bad-input cases of both are in badInput/).
add_test(NAME utilities.checkCaseGeometry
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkCaseGeometry.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(utilities.checkCaseGeometry PROPERTIES LABELS utilities TIMEOUT 120
    REQUIRED_FILES "$<TARGET_FILE:checkCase>;$<TARGET_FILE:fvpDictionary>;$<TARGET_FILE:particleGen>")

# etc/RunFunctions and etc/CleanFunctions with a fake application (no solver run; a second), and
# every tutorial's Allclean/Allrun using them.
add_test(NAME utilities.runFunctions
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testRunFunctions.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(utilities.runFunctions PROPERTIES LABELS utilities TIMEOUT 60
    ENVIRONMENT "PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}"
    REQUIRED_FILES "$<TARGET_FILE:fvpDictionary>")

# A tutorial copied out of the source tree runs with OPENFVP_ETC (and says so without it).
add_test(NAME utilities.copiedTutorial
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testCopiedTutorial.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(utilities.copiedTutorial PROPERTIES LABELS utilities TIMEOUT 300
    REQUIRED_FILES "$<TARGET_FILE:fvpFlow>")

# bin/fvpPlot on the series of a short demFlow run, and its --live mode on a file that appears
# and is written while it runs (skipped without Debian's matplotlib).
add_test(NAME utilities.fvpPlot
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testFvpPlot.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(utilities.fvpPlot PROPERTIES LABELS utilities TIMEOUT 120
    SKIP_RETURN_CODE 77
    REQUIRED_FILES "$<TARGET_FILE:particleGen>;$<TARGET_FILE:demFlow>")

# --help, -h and an unknown option of the scripts in bin/.
add_test(NAME utilities.scriptHelp
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testScriptHelp.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(utilities.scriptHelp PROPERTIES LABELS utilities TIMEOUT 60)

# bin/fvpEnsemble: a valid two-member ensemble succeeds; one whose members all fail exits 1 and
# names them.
add_test(NAME utilities.ensembleFailure
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testEnsembleFailure.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(utilities.ensembleFailure PROPERTIES LABELS utilities TIMEOUT 120
    REQUIRED_FILES "$<TARGET_FILE:particleGen>;$<TARGET_FILE:demFlow>;$<TARGET_FILE:fvpDictionary>")
