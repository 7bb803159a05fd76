include(GoogleTest)

# Unit tests: every tests/unit/*.cpp goes into one GoogleTest executable, label "unit".
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unitTests ${unit_sources})
target_link_libraries(unitTests PRIVATE OpenFVP::coupling openfvp_testsupport GTest::gtest GTest::gtest_main openfvp_warnings)
target_compile_definitions(unitTests PRIVATE
    OPENFVP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    OPENFVP_VALIDATION_DIR="${PROJECT_SOURCE_DIR}/../shared/validation")
if(OPENFVP_WITH_VTK)
    target_link_libraries(unitTests PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
endif()
gtest_discover_tests(unitTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_subdirectory(support)
foreach(sub install testSolver badInput verification regression reliability tutorials postProcess render
            utilities fvp dem coupling allocation stability fuzz bench)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
        add_subdirectory(${sub})
    endif()
endforeach()

# docs/reference.md is generated from the parameter declarations and must not drift from them
# (it lists every optional model: checked in a build that has them all).
if(OPENFVP_WITH_VTK AND OPENFVP_WITH_SUITESPARSE AND OPENFVP_HAVE_HYPRE)
add_test(NAME docs.referenceIsUpToDate
    COMMAND ${CMAKE_COMMAND} -DFVPINFO=$<TARGET_FILE:fvpInfo> -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/reference.md
            -P ${CMAKE_CURRENT_SOURCE_DIR}/checkReference.cmake)
set_tests_properties(docs.referenceIsUpToDate PROPERTIES LABELS docs)
endif()

# The defaults docs/userGuide.md shows in its blocks marked ```yaml defaults <dictionary> must be
# the code's (every optional model not needed: only the sections those blocks use are read).
add_test(NAME docs.userGuideDefaultsMatch
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkUserGuideDefaults.py $<TARGET_FILE:fvpInfo>
            $<TARGET_FILE:fvpDictionary> ${PROJECT_SOURCE_DIR}/docs/userGuide.md)
set_tests_properties(docs.userGuideDefaultsMatch PROPERTIES LABELS docs TIMEOUT 60)

# The lattice growth rates docs/validation/hydrostatic.md quotes (pminFlutter.py, numpy).
add_test(NAME docs.pminFlutterRates
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkPminFlutter.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.pminFlutterRates PROPERTIES LABELS docs TIMEOUT 300)
# particleGen's triangular tank against tutorials/fvp/hydrostaticTank/triangularTank.py.
add_test(NAME docs.triangularTankIsParticleGens
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkTriangularTank.sh ${PROJECT_SOURCE_DIR}
            ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(docs.triangularTankIsParticleGens PROPERTIES LABELS docs TIMEOUT 120)
# freeSurfaceModes.py's two rates (about a minute of CPU each).
add_test(NAME docs.freeSurfaceModeRates
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkFreeSurfaceModes.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.freeSurfaceModeRates PROPERTIES LABELS docs TIMEOUT 900)
