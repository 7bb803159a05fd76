# A user plugin built against an installed OpenFVP: the smallest complete example.
cmake_minimum_required(VERSION 3.20)
project(particleCountPlugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(OpenFVP REQUIRED)
add_library(particleCount MODULE ParticleCount.cpp)
target_link_libraries(particleCount PRIVATE OpenFVP::core)
