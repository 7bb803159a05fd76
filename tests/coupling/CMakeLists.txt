# libcoupling tests (issue 5), label unit: the PMS projection, the bodyParticles generator and a
# tiny coupled system (rigidity, restart and thread determinism, the checks of its input).
file(GLOB coupling_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(couplingUnitTests ${coupling_test_sources})
target_link_libraries(couplingUnitTests PRIVATE OpenFVP::coupling openfvp_testsupport GTest::gtest GTest::gtest_main
                      openfvp_warnings)
gtest_discover_tests(couplingUnitTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_test(NAME coupling.sceneWithoutBodiesIsFvpFlow COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fluidOnlyScene.sh)
set_tests_properties(coupling.sceneWithoutBodiesIsFvpFlow PROPERTIES LABELS unit TIMEOUT 300
    ENVIRONMENT "OMP_NUM_THREADS=1;PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")
