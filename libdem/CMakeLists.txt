# libdem: distinct element method for rigid bodies (METHOD §10).
file(GLOB_RECURSE dem_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
openfvp_add_library(dem ALIAS dem SOURCES ${dem_sources} PUBLIC_LIBS OpenFVP::core)
