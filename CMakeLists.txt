cmake_minimum_required(VERSION 3.20)
project(OpenFVP VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Solid-fluid mixture flows with moving particle methods (FVP + DEM + PMS)")

# ---------------------------------------------------------------------------
# Build options
# ---------------------------------------------------------------------------
option(OPENFVP_WITH_VTK "Build the VTU writer (vtkWrite function object, fvpToVTK)" ON)
option(OPENFVP_WITH_SUITESPARSE "Build the CHOLMOD linear solver" ON)
option(OPENFVP_WITH_HYPRE "Build the boomerAMG linear solver when hypre and MPI are found" ON)
option(OPENFVP_WITH_OPENMP "Parallelise particle loops with OpenMP" ON)
option(OPENFVP_BUILD_TESTS "Build the test suite" ON)
option(OPENFVP_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
# Installed binaries find the installed libraries; build-tree binaries find the build tree.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(OpenFVPHelpers)
include(Sanitizers)

# ---------------------------------------------------------------------------
# Dependencies (Debian packages; see etc/install-dependencies)
# ---------------------------------------------------------------------------
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

if(OPENFVP_WITH_OPENMP)
    find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()

if(OPENFVP_WITH_VTK)
    find_package(VTK COMPONENTS CommonCore CommonDataModel IOXML QUIET)
    if(NOT VTK_FOUND)
        message(FATAL_ERROR "VTK not found: install libvtk9-dev (etc/install-dependencies) "
                            "or configure with -DOPENFVP_WITH_VTK=OFF")
    endif()
endif()

if(OPENFVP_WITH_SUITESPARSE)
    find_package(CHOLMOD)
    if(NOT CHOLMOD_FOUND)
        message(FATAL_ERROR "CHOLMOD not found: install libsuitesparse-dev "
                            "(etc/install-dependencies) or configure with -DOPENFVP_WITH_SUITESPARSE=OFF")
    endif()
endif()

# hypre (BoomerAMG) is optional and auto-detected: without it (or with OPENFVP_WITH_HYPRE=OFF)
# the solver boomerAMG is not built nor registered, and everything else is unchanged.
set(OPENFVP_HAVE_HYPRE OFF)
if(OPENFVP_WITH_HYPRE)
    find_package(HYPRE 2.20)
    if(HYPRE_FOUND)
        set(OPENFVP_HAVE_HYPRE ON)
        message(STATUS "OpenFVP: linear solver boomerAMG (hypre ${HYPRE_VERSION})")
    else()
        message(STATUS "OpenFVP: hypre or MPI not found, linear solver boomerAMG not built "
                       "(install libhypre-dev, etc/install-dependencies)")
    endif()
endif()

# Warnings on for our own targets only.
add_library(openfvp_warnings INTERFACE)
target_compile_options(openfvp_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)

set(OPENFVP_ETC_DIR "${CMAKE_CURRENT_SOURCE_DIR}/etc")
set(OPENFVP_INSTALL_ETC_DIR "${CMAKE_INSTALL_FULL_DATADIR}/openfvp/etc")

# ---------------------------------------------------------------------------
# Libraries and applications
# ---------------------------------------------------------------------------
add_subdirectory(libcore)
add_subdirectory(libfvp)
add_subdirectory(libdem)
add_subdirectory(libcoupling)
add_subdirectory(applications)

if(OPENFVP_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()

if(OPENFVP_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()

# ---------------------------------------------------------------------------
# Install and package config (find_package(OpenFVP) for user plugins)
# ---------------------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(EXPORT OpenFVPTargets NAMESPACE OpenFVP:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/OpenFVP)
configure_package_config_file(cmake/OpenFVPConfig.cmake.in
    ${CMAKE_BINARY_DIR}/OpenFVPConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/OpenFVP)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/OpenFVPConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/OpenFVPConfig.cmake ${CMAKE_BINARY_DIR}/OpenFVPConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/OpenFVP)
install(DIRECTORY etc/ DESTINATION ${CMAKE_INSTALL_DATADIR}/openfvp/etc
    USE_SOURCE_PERMISSIONS PATTERN "install-dependencies" EXCLUDE)
