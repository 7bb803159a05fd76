# The waltonBraun contact law as a plugin, built against an installed OpenFVP:
#   cmake -S plugin -B plugin/build -DCMAKE_PREFIX_PATH=<OpenFVP prefix> && cmake --build plugin/build
cmake_minimum_required(VERSION 3.20)
project(waltonBraunContact LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
find_package(OpenFVP REQUIRED)
add_library(waltonBraun MODULE WaltonBraun.cpp)
# OpenFVP::dem brings libcore and the contact-model interfaces (and stiffnessFromBlock).
target_link_libraries(waltonBraun PRIVATE OpenFVP::dem)
