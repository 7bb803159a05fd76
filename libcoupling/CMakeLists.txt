# libcoupling: PMS coupling and DEM sub-cycling (METHOD §7-10.7); also registerAllModels().
file(GLOB_RECURSE coupling_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
openfvp_add_library(coupling ALIAS coupling SOURCES ${coupling_sources}
    PUBLIC_LIBS OpenFVP::core OpenFVP::fvp OpenFVP::dem)
