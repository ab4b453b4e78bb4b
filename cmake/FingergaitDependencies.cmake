# Every package of the design, found once, from the start (Debian 12 packages; see
# scripts/install_deps.sh for the list that provides them).

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(box2d 2.4 REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Freetype REQUIRED)

find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# OpenGL's headers only (libgl-dev): every GL entry point is looked up through the context
# (GlContext::get_proc_address), so nothing links libGL. OSMesa needs nothing at build time:
# libOSMesa is opened with dlopen when a context is made, and its few declarations live in
# render/src/osmesa_abi.h, so fingergait builds where Mesa (>= 25.1) no longer ships OSMesa.
find_path(OPENGL_HEADERS_DIR GL/glext.h REQUIRED)
if(NOT TARGET fingergait_gl_headers)
  add_library(fingergait_gl_headers INTERFACE)
  target_include_directories(fingergait_gl_headers SYSTEM INTERFACE ${OPENGL_HEADERS_DIR})
endif()

# Exact rational arithmetic for the tests' reference verdicts (tests/support/exact_oracle.h;
# GMP's C++ interface), so looked for only where tests, benchmarks or fuzzers are built. The
# libraries need none: core's exact signs are floating-point expansions
# (core/src/exact_sign.cpp).
if(FINGERGAIT_BUILD_TESTS OR FINGERGAIT_BUILD_BENCH OR FINGERGAIT_FUZZ)
  find_path(GMP_INCLUDE_DIR gmpxx.h REQUIRED)
  find_library(GMP_LIBRARY gmp REQUIRED)
  find_library(GMPXX_LIBRARY gmpxx REQUIRED)
  if(NOT TARGET fingergait_gmp)
    add_library(fingergait_gmp INTERFACE)
    target_include_directories(fingergait_gmp SYSTEM INTERFACE ${GMP_INCLUDE_DIR})
    target_link_libraries(fingergait_gmp INTERFACE ${GMPXX_LIBRARY} ${GMP_LIBRARY})
  endif()
endif()

# The gait transfer's path planner (OMPL's RRT-Connect, sim/src/gait_path.cpp). OMPL's
# config gives variables only; the interface target holds its headers as system paths (its
# list also names /usr/include, which would upset the compiler's own include order) and
# libompl alone: the shared library names its own dependencies, while the Boost entries of
# OMPL_LIBRARIES are development symlinks Debian's libompl-dev does not pull in.
find_package(ompl REQUIRED)
if(NOT TARGET fingergait_ompl)
  find_library(FINGERGAIT_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
  set(FINGERGAIT_OMPL_INCLUDE_DIRS ${OMPL_INCLUDE_DIRS})
  list(REMOVE_ITEM FINGERGAIT_OMPL_INCLUDE_DIRS /usr/include /usr/local/include)
  add_library(fingergait_ompl INTERFACE)
  target_include_directories(fingergait_ompl SYSTEM INTERFACE ${FINGERGAIT_OMPL_INCLUDE_DIRS})
  target_link_libraries(fingergait_ompl INTERFACE ${FINGERGAIT_OMPL_LIBRARY})
endif()

if(FINGERGAIT_BUILD_TESTS OR FINGERGAIT_BUILD_BENCH)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  find_package(Qhull REQUIRED)
  find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
  find_library(GLPK_LIBRARY glpk REQUIRED)
  add_library(fingergait_glpk INTERFACE)
  target_include_directories(fingergait_glpk SYSTEM INTERFACE ${GLPK_INCLUDE_DIR})
  target_link_libraries(fingergait_glpk INTERFACE ${GLPK_LIBRARY})
  # MuJoCo 2.2 (Debian's libmujoco-dev) replays the exports in tests/mujoco/; the library
  # itself writes the exports as text and links no MuJoCo.
  find_package(mujoco 2.2 REQUIRED)
endif()
