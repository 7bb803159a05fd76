# libfvp: the finite volume particle fluid (METHOD §1-6, §12).
file(GLOB_RECURSE fvp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The CHOLMOD linear solver (linear/Cholmod.cpp) only with OPENFVP_WITH_SUITESPARSE (the
# top-level CMakeLists.txt finds CHOLMOD::CHOLMOD, cmake/FindCHOLMOD.cmake). CHOLMOD is linked
# privately: no installed header includes cholmod.h.
set(fvp_private_libs)
if(OPENFVP_WITH_SUITESPARSE)
    list(APPEND fvp_private_libs CHOLMOD::CHOLMOD)
else()
    list(REMOVE_ITEM fvp_sources ${CMAKE_CURRENT_SOURCE_DIR}/linear/Cholmod.cpp)
endif()

# The BoomerAMG solver (linear/BoomerAmg.cpp) only when hypre and MPI were found
# (OPENFVP_HAVE_HYPRE, cmake/FindHYPRE.cmake); linked privately like CHOLMOD.
if(OPENFVP_HAVE_HYPRE)
    list(APPEND fvp_private_libs HYPRE::HYPRE)
else()
    list(REMOVE_ITEM fvp_sources ${CMAKE_CURRENT_SOURCE_DIR}/linear/BoomerAmg.cpp)
endif()

openfvp_add_library(fvp ALIAS fvp SOURCES ${fvp_sources} PUBLIC_LIBS OpenFVP::core
    PRIVATE_LIBS ${fvp_private_libs})

if(OPENFVP_WITH_SUITESPARSE)
    # Seen by registerFvpModels.cpp, which registers the solver `cholmod` only then.
    target_compile_definitions(openfvp_fvp PRIVATE OPENFVP_HAVE_CHOLMOD=1)
endif()
if(OPENFVP_HAVE_HYPRE)
    # Seen by registerFvpModels.cpp, which registers the solver `boomerAMG` only then.
    target_compile_definitions(openfvp_fvp PRIVATE OPENFVP_HAVE_HYPRE=1)
endif()
