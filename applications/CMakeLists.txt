# Helpers shared by every main: error reporting, the solver main.
add_library(openfvp_appcommon STATIC common/AppMain.cpp)
target_link_libraries(openfvp_appcommon PUBLIC OpenFVP::coupling CLI11::CLI11 PRIVATE openfvp_warnings)
target_include_directories(openfvp_appcommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)

file(GLOB app_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/solvers/* ${CMAKE_CURRENT_SOURCE_DIR}/utilities/*)
foreach(dir ${app_dirs})
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
