# libdem tests (issue 3).
#   demUnitTests          (label unit):         contact kernels and models, walls, bodies, state
#   demVerificationTests  (label verification): analytic DEM references of
#                         ../shared/validation/dem_*.csv, resting pile, restart and thread
#                         determinism of demFlow run as a process. Each test takes < 10 s.
set(dem_unit_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_demKernels.cpp
                     ${CMAKE_CURRENT_SOURCE_DIR}/test_demModels.cpp
                     ${CMAKE_CURRENT_SOURCE_DIR}/test_demSystem.cpp)
add_executable(demUnitTests ${dem_unit_sources})
target_link_libraries(demUnitTests PRIVATE OpenFVP::dem GTest::gtest GTest::gtest_main
                      openfvp_warnings)
target_compile_definitions(demUnitTests PRIVATE
    OPENFVP_VALIDATION_DIR="${PROJECT_SOURCE_DIR}/../shared/validation")
gtest_discover_tests(demUnitTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

set(dem_verification_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_demRestitution.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/test_demIncline.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/test_demPiles.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/test_demFlow.cpp)
add_executable(demVerificationTests ${dem_verification_sources})
target_link_libraries(demVerificationTests PRIVATE OpenFVP::dem openfvp_testsupport GTest::gtest
                      GTest::gtest_main openfvp_warnings)
target_compile_definitions(demVerificationTests PRIVATE
    OPENFVP_VALIDATION_DIR="${PROJECT_SOURCE_DIR}/../shared/validation")
add_dependencies(demVerificationTests demFlow)
gtest_discover_tests(demVerificationTests PROPERTIES LABELS verification TIMEOUT 60
                     DISCOVERY_TIMEOUT 60)
