# libfvp unit tests: every tests/fvp/*.cpp goes into one GoogleTest executable, label "unit".
file(GLOB fvp_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fvpUnitTests ${fvp_test_sources})
target_link_libraries(fvpUnitTests PRIVATE OpenFVP::fvp openfvp_testsupport GTest::gtest GTest::gtest_main
                      openfvp_warnings)
gtest_discover_tests(fvpUnitTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The 1-vs-2-thread tests of the fluid step and of the stabilisers with every loop on its
# parallel path (the tiny cases are below the parallel threshold otherwise, so that both runs
# of the plain test are serial).
add_test(NAME fvp.threadsEveryLoopParallel
         COMMAND fvpUnitTests
                 --gtest_filter=FvpSystem.OneAndTwoThreadsAreBitwiseIdentical:FvpSystem.StabilisersOneAndTwoThreadsAreBitwiseIdentical:FvpStabilisationThreads.*:*PairWeightsAreTheKernelOfEveryPairBitwise*)
set_tests_properties(fvp.threadsEveryLoopParallel PROPERTIES LABELS unit TIMEOUT 120
    ENVIRONMENT "OPENFVP_PARALLEL_THRESHOLD=1")
