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

# ccache (Debian's) makes the test command's repeated builds cheap, when it is there.
find_program(FINGERGAIT_CCACHE ccache)
if(FINGERGAIT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${FINGERGAIT_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${FINGERGAIT_CCACHE})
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
include(FingergaitPython)

add_subdirectory(core)
add_subdirectory(contact)
add_subdirectory(sim)
add_subdirectory(record)
add_subdirectory(mjcf)
add_subdirectory(plan)
add_subdirectory(render)
add_subdirectory(figures)
add_subdirectory(cli)
if(FINGERGAIT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FINGERGAIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The installed package: find_package(fingergait) gives fingergait::core, ::contact, ::sim,
# ::record, ::mjcf, ::plan, ::render and ::figures (tests/consumer builds against it;
# scripts/check_package.sh). The libraries are static, so their private link dependencies are
# in the export too, as $<LINK_ONLY:...>: the two interface targets of
# FingergaitDependencies.cmake the libraries use go along as fingergait::gl_headers and
# fingergait::ompl (system paths only), and fingergaitConfig.cmake finds every package the
# module targets name.
set_target_properties(fingergait_gl_headers PROPERTIES EXPORT_NAME gl_headers)
set_target_properties(fingergait_ompl PROPERTIES EXPORT_NAME ompl)
install(TARGETS fingergait_gl_headers fingergait_ompl EXPORT fingergaitTargets)
set(FINGERGAIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fingergait)
install(EXPORT fingergaitTargets NAMESPACE fingergait:: DESTINATION ${FINGERGAIT_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/fingergaitConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fingergaitConfig.cmake INSTALL_DESTINATION ${FINGERGAIT_CMAKE_DIR})
# 0.x: a new minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fingergaitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fingergaitConfig.cmake
              ${PROJECT_BINARY_DIR}/fingergaitConfigVersion.cmake
        DESTINATION ${FINGERGAIT_CMAKE_DIR})

if(FINGERGAIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FINGERGAIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
