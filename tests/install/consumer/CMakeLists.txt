# A project of a vleader user: finds the installed package and links its libraries.
cmake_minimum_required(VERSION 3.20)
project(vleader_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(vleader 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE vleader::scenarios vleader::results)
