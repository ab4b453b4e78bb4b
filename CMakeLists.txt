cmake_minimum_required(VERSION 3.25)
project(fingergait VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Force closure, rolling manipulation and finger gaits of planar objects")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FINGERGAIT_WERROR "Treat warnings as errors" OFF)
option(FINGERGAIT_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

set(FINGERGAIT_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(FINGERGAIT_TOP_LEVEL ON)
endif()
option(FINGERGAIT_BUILD_TESTS "Build the test suite" ${FINGERGAIT_TOP_LEVEL})
option(FINGERGAIT_BUILD_BENCH "Build the benchmarks" ${FINGERGAIT_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FingergaitOptions)
include(FingergaitDependencies)

add_subdirectory(core)
add_subdirectory(contact)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(cli)

if(FINGERGAIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FINGERGAIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
