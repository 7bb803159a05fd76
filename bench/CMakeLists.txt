# Google Benchmark programs; not part of ctest. Run them from the build tree, e.g.
#   build/bin/benchNeighbours --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE OpenFVP::coupling benchmark::benchmark openfvp_warnings)
endforeach()
# The linear-solver benchmark builds its matrices with the header of the solver tests.
target_include_directories(benchLinearSolvers PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
