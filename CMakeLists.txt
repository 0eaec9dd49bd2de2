cmake_minimum_required(VERSION 3.20)
project(vleader VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Formations of quadrotors led by a dynamic virtual leader: plan, simulate, draw"
  HOMEPAGE_URL "https://github.com/vleader/vleader")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VLEADER_BUILD_TESTS "Build the test suite" ON)
option(VLEADER_BUILD_BENCH "Build the Google Benchmark suites" ON)
set(VLEADER_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(VLEADER_SANITIZE)
  add_compile_options(-fsanitize=${VLEADER_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${VLEADER_SANITIZE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(VleaderHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

# Where the shipped data lives: an installed vleader finds its scenarios at this path relative
# to its own binary (share/vleader/scenarios), a build tree's binary in the source tree.
set(VLEADER_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(VLEADER_DATADIR ${CMAKE_INSTALL_DATADIR}/vleader)
file(RELATIVE_PATH VLEADER_DATA_FROM_BIN /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${VLEADER_DATADIR})

add_subdirectory(common)
add_subdirectory(scene)
add_subdirectory(results)
add_subdirectory(planner)
add_subdirectory(scenarios)
add_subdirectory(render)
add_subdirectory(importers)
add_subdirectory(cli)

include(VleaderInstall)

if(VLEADER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VLEADER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
