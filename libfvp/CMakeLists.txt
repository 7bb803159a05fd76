# libfvp: the finite volume particle fluid (METHOD §1-6, §12).
file(GLOB_RECURSE fvp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
openfvp_add_library(fvp ALIAS fvp SOURCES ${fvp_sources} PUBLIC_LIBS OpenFVP::core)
