# The test-only solver module (a plugin, never installed) and the driver tests that use it:
# restart equivalence, signals, write control, function objects, time-directory names.
add_library(testSolverModule MODULE TestParticles.cpp)
target_link_libraries(testSolverModule PRIVATE OpenFVP::core openfvp_warnings)
set_target_properties(testSolverModule PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/lib)

add_executable(driverTests test_driver.cpp)
target_link_libraries(driverTests PRIVATE OpenFVP::core openfvp_testsupport GTest::gtest GTest::gtest_main openfvp_warnings)
target_compile_definitions(driverTests PRIVATE
    OPENFVP_TEST_PLUGIN="$<TARGET_FILE:testSolverModule>"
    OPENFVP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(driverTests fvpRun fvpInfo testSolverModule)
if(OPENFVP_WITH_VTK)
    target_link_libraries(driverTests PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
    add_dependencies(driverTests fvpToVTK)
endif()
gtest_discover_tests(driverTests PROPERTIES LABELS driver DISCOVERY_TIMEOUT 60)
