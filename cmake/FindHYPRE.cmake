# Find hypre (Debian: libhypre-dev) and the MPI it is built against (Debian: OpenMPI, through
# libopenmpi-dev / mpi-default-dev). Defines HYPRE::HYPRE (hypre, plus MPI::MPI_CXX unless hypre
# was configured sequential) and HYPRE_VERSION (from HYPRE_config.h).
#
# pkg-config first (a hypre installed from source ships HYPRE.pc), then the Debian layout:
# /usr/include/hypre/HYPRE.h and libHYPRE.so. Quiet when it is not found: the solver boomerAMG
# is optional (OPENFVP_WITH_HYPRE, top-level CMakeLists.txt).
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
    pkg_check_modules(PC_HYPRE QUIET HYPRE)
endif()
find_path(HYPRE_INCLUDE_DIR HYPRE.h HINTS ${PC_HYPRE_INCLUDE_DIRS} PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY NAMES HYPRE HINTS ${PC_HYPRE_LIBRARY_DIRS})

set(HYPRE_VERSION "")
set(HYPRE_SEQUENTIAL OFF)
if(HYPRE_INCLUDE_DIR AND EXISTS "${HYPRE_INCLUDE_DIR}/HYPRE_config.h")
    file(STRINGS "${HYPRE_INCLUDE_DIR}/HYPRE_config.h" hypre_version_line
         REGEX "^#define HYPRE_RELEASE_VERSION ")
    string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" HYPRE_VERSION "${hypre_version_line}")
    file(STRINGS "${HYPRE_INCLUDE_DIR}/HYPRE_config.h" hypre_sequential_line
         REGEX "^#define HYPRE_SEQUENTIAL")
    if(hypre_sequential_line)
        set(HYPRE_SEQUENTIAL ON)
    endif()
endif()

# hypre's API is C, but its headers include mpi.h: MPI's C++ bindings (deprecated) stay out.
set(hypre_mpi_ok ON)
if(NOT HYPRE_SEQUENTIAL)
    set(MPI_CXX_SKIP_MPICXX ON)
    find_package(MPI QUIET COMPONENTS CXX)
    if(NOT MPI_CXX_FOUND)
        set(hypre_mpi_ok OFF)
    endif()
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(HYPRE
    REQUIRED_VARS HYPRE_LIBRARY HYPRE_INCLUDE_DIR hypre_mpi_ok
    VERSION_VAR HYPRE_VERSION)
if(HYPRE_FOUND AND NOT TARGET HYPRE::HYPRE)
    add_library(HYPRE::HYPRE UNKNOWN IMPORTED)
    set_target_properties(HYPRE::HYPRE PROPERTIES
        IMPORTED_LOCATION "${HYPRE_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR}")
    if(NOT HYPRE_SEQUENTIAL)
        set_property(TARGET HYPRE::HYPRE APPEND PROPERTY INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
    endif()
endif()
mark_as_advanced(HYPRE_INCLUDE_DIR HYPRE_LIBRARY)
