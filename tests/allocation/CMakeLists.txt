# Issue 8: no heap allocation inside the time step (label unit). The executable links the
# allocation counter (tests/support/AllocationCounter.hpp), which replaces operator new and the
# C allocator for the whole process; the other test executables keep the ordinary ones.
add_executable(allocationTests ${CMAKE_CURRENT_SOURCE_DIR}/test_allocationCounter.cpp
                               ${CMAKE_CURRENT_SOURCE_DIR}/test_solverAllocations.cpp)
target_link_libraries(allocationTests PRIVATE openfvp_allocationcounter OpenFVP::coupling
                      openfvp_testsupport GTest::gtest GTest::gtest_main openfvp_warnings)
gtest_discover_tests(allocationTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
