# libcore: infrastructure shared by every physics library; no physics.
file(GLOB core_sources CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/config/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/error/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/selection/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/particles/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/neighbour/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/time/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/functionObjects/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/driver/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/preprocessing/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/motion/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp)
if(OPENFVP_WITH_VTK)
    file(GLOB vtk_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vtk/*.cpp)
    list(APPEND core_sources ${vtk_sources})
endif()

set(core_public_libs yaml-cpp Eigen3::Eigen fmt::fmt Threads::Threads ${CMAKE_DL_LIBS})
if(OPENFVP_WITH_OPENMP)
    list(APPEND core_public_libs OpenMP::OpenMP_CXX)
endif()
set(core_private_libs)
if(OPENFVP_WITH_VTK)
    list(APPEND core_private_libs VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
endif()

openfvp_add_library(core ALIAS core SOURCES ${core_sources}
    PUBLIC_LIBS ${core_public_libs} PRIVATE_LIBS ${core_private_libs})

target_compile_definitions(openfvp_core
    PUBLIC $<$<BOOL:${OPENFVP_WITH_VTK}>:OPENFVP_WITH_VTK=1>
    PRIVATE OPENFVP_VERSION="${PROJECT_VERSION}"
            OPENFVP_SOURCE_ETC_DIR="${OPENFVP_ETC_DIR}"
            OPENFVP_INSTALL_ETC_DIR="${OPENFVP_INSTALL_ETC_DIR}")
