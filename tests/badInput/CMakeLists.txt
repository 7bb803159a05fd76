# Bad-input tests: every directory under cases/ is one broken case that an application must refuse
# with a precise message (file, line:column, key path, how to fix), the right exit code, and
# without writing anything into the case. See README.md.

# Writes a valid (or deliberately broken) 0/state.fvp for the testParticles module.
add_executable(makeTestState makeTestState.cpp)
target_link_libraries(makeTestState PRIVATE OpenFVP::core openfvp_warnings)
set_target_properties(makeTestState PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/badInput)

# Broken plugins, next to libtestSolverModule.so.
add_library(noRegistration MODULE plugins/NoRegistration.cpp)
target_link_libraries(noRegistration PRIVATE openfvp_warnings)
add_library(duplicateModel MODULE plugins/DuplicateModel.cpp)
target_link_libraries(duplicateModel PRIVATE OpenFVP::core openfvp_warnings)
set_target_properties(noRegistration duplicateModel PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/lib)

# Everything the cases run; built by default, so `cmake --build` before ctest is enough.
add_custom_target(badInputDeps ALL)
add_dependencies(badInputDeps fvpRun fvpInfo particleGen fvpFlow demFlow fvpDemFlow fvpPostProcess
    centroidProbe fvpDictionary checkCase testSolverModule makeTestState noRegistration
    duplicateModel)
if(OPENFVP_WITH_VTK)
    add_dependencies(badInputDeps fvpToVTK)
endif()

find_program(BASH_PROGRAM bash REQUIRED)
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/runBadInput.sh)
file(GLOB case_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*)
list(SORT case_dirs)
foreach(dir ${case_dirs})
    if(NOT IS_DIRECTORY ${dir})
        continue()
    endif()
    get_filename_component(name ${dir} NAME)
    add_test(NAME badInput.${name}
        COMMAND ${BASH_PROGRAM} ${runner} ${dir} $<TARGET_FILE_DIR:fvpRun>
                $<TARGET_FILE_DIR:testSolverModule> $<TARGET_FILE:makeTestState>)
    set_tests_properties(badInput.${name} PROPERTIES
        LABELS badInput
        TIMEOUT 20
        REQUIRED_FILES "$<TARGET_FILE:fvpRun>;$<TARGET_FILE:fvpInfo>;$<TARGET_FILE:makeTestState>;$<TARGET_FILE:testSolverModule>;$<TARGET_FILE:noRegistration>;$<TARGET_FILE:duplicateModel>")
    # Cases that use the vtkWrite function object or fvpToVTK need the VTK build.
    if(EXISTS ${dir}/needsVtk AND NOT OPENFVP_WITH_VTK)
        set_tests_properties(badInput.${name} PROPERTIES DISABLED TRUE)
    endif()
endforeach()
