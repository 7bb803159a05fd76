add_library(openfvp_testsupport STATIC CaseRunner.cpp)
target_include_directories(openfvp_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(openfvp_testsupport PRIVATE OPENFVP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_link_libraries(openfvp_testsupport PRIVATE openfvp_warnings)

# The allocation counter (AllocationCounter.hpp): an object library, so that its replacements of
# operator new and malloc are linked into the executables that use it, and only into those.
add_library(openfvp_allocationcounter OBJECT AllocationCounter.cpp)
target_include_directories(openfvp_allocationcounter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(openfvp_allocationcounter PRIVATE openfvp_warnings)
