# Issue 8: no heap allocation inside the time step (label unit). The executable links the
# allocation counter (tests/support/AllocationCounter.hpp), which replaces operator new and the
# C allocator for the whole process; the other test executables keep the ordinary ones.
add_executable(allocationTests ${CMAKE_CURRENT_SOURCE_DIR}/test_allocationCounter.cpp
                               ${CMAKE_CURRENT_SOURCE_DIR}/test_driverAllocations.cpp
                               ${CMAKE_CURRENT_SOURCE_DIR}/test_solverAllocations.cpp
                               ${CMAKE_CURRENT_SOURCE_DIR}/test_stepAllocations.cpp)
target_link_libraries(allocationTests PRIVATE openfvp_allocationcounter OpenFVP::coupling
                      openfvp_testsupport GTest::gtest GTest::gtest_main openfvp_warnings)
gtest_discover_tests(allocationTests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The step cases again on 2 OpenMP threads with every loop on its parallel path
# (OPENFVP_PARALLEL_THRESHOLD=1): libgomp keeps a team of several threads between regions.
add_test(NAME allocation.twoThreads
         COMMAND allocationTests --gtest_filter=StepAllocations.*)
set_tests_properties(allocation.twoThreads PROPERTIES LABELS unit TIMEOUT 120
    ENVIRONMENT "OPENFVP_ALLOCATION_THREADS=2;OPENFVP_PARALLEL_THRESHOLD=1")
