# ctest -j starts the dearest tests first (COST), so that a parallel run does not end on one
# long test alone: a fresh clone has no CTestCostData.txt to order them by. The costs are the
# seconds each took in the test command's runs at 9d92dfb (the sanitizer build's where it
# runs the test, the Release build's otherwise); fingergait_test_cost(NAME) gives a test of
# the current directory its own.
set(fingergait_test_costs
    plan_planner_chosen_grasps_test 66 cli_cli_test 57 bad_bad_input_test 46
    plan_hidden_long_tasks_test 40 plan_planner_whole_turns_test 37 python_bindings 29
    support_test 28 cli_run_record_test 24 figures_view_browser_test 18
    cli_compare_command_test 17 plan_planner_superellipse_test 16 plan_planner_test 15
    mujoco_replay_test 12 plan_hidden_tasks_test 7)
function(fingergait_test_cost test)
  list(FIND fingergait_test_costs ${test} at)
  if(at GREATER_EQUAL 0)
    math(EXPR at "${at} + 1")
    list(GET fingergait_test_costs ${at} cost)
    set_tests_properties(${test} PROPERTIES COST ${cost})
  endif()
endfunction()

# One helper turns a test file into a test target: tests/<module>/<name>_test.cpp becomes
# the executable <module>_<name>_test, registered with ctest (with ARGS, if given). PROGRAM: the test runs the
# built fingergait, whose path it gets as FINGERGAIT_EXE (support/test_paths.h); under the sanitizers the
# program's GL allocations are suppressed as tests/render/lsan.supp says, and llvmpipe
# draws on the calling thread (LP_NUM_THREADS=0) and keeps no shader cache (whose writer is
# a thread of its own): LeakSanitizer's stop-the-world at exit has crashed ("Tracer caught
# signal 11") while Mesa's threads wound down.
function(fingergait_add_test source)
  cmake_parse_arguments(ARG "PROGRAM" "" "LIBS;LABELS;ARGS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  fingergait_test_target(${name} "${source}" "${ARG_LIBS}" "${ARG_LABELS}" "${ARG_ARGS}" ${ARG_PROGRAM})
endfunction()

# Small unit tests of one module, each file still named after the source it tests
# (tests/<module>/<name>_test.cpp for <module>/src/<name>.cpp), linked into one executable
# <module>_<NAME>: one link instead of one per file.
#   fingergait_add_test_suite(NAME SOURCES a_test.cpp b_test.cpp ... LIBS ...)
function(fingergait_add_test_suite suite)
  cmake_parse_arguments(ARG "PROGRAM" "" "SOURCES;LIBS;LABELS;ARGS" ${ARGN})
  fingergait_test_target(${suite} "${ARG_SOURCES}" "${ARG_LIBS}" "${ARG_LABELS}" "${ARG_ARGS}" ${ARG_PROGRAM})
endfunction()

# The headers nearly every test includes, compiled once and reused by every test target
# (REUSE_FROM needs the same compile options, which fingergait_target_defaults gives all of
# them): googletest alone costs about 1.3 s of each test file's compilation at -O2, Eigen as
# much again, and the test command compiles every test twice (Release, ASan). Its host is an
# executable (of no test), so that it is compiled as the tests are (-fPIE, which GCC's
# precompiled headers must share).
add_executable(fingergait_test_pch support/pch.cpp)
target_link_libraries(fingergait_test_pch PRIVATE GTest::gtest GTest::gtest_main Eigen3::Eigen)
fingergait_target_defaults(fingergait_test_pch)
target_precompile_headers(fingergait_test_pch PRIVATE
  <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry>
  <algorithm> <cmath> <filesystem> <fstream> <limits> <string> <variant> <vector>)

# The one place a test executable is made: <module>_<name> from SOURCES, gtest's main, the
# test support headers and data, ctest's registration; PROGRAM as above.
function(fingergait_test_target name sources libs labels args program)
  get_filename_component(dir ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(target ${dir}_${name})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  fingergait_test_data(${target})
  fingergait_target_defaults(${target})
  target_precompile_headers(${target} REUSE_FROM fingergait_test_pch)
  add_test(NAME ${target} COMMAND ${target} ${args})
  set_tests_properties(${target} PROPERTIES LABELS "${dir};${labels}" TIMEOUT 600)
  fingergait_test_cost(${target})
  if(program)
    add_dependencies(${target} fingergait)
    if(FINGERGAIT_SANITIZE)
      set_tests_properties(${target} PROPERTIES ENVIRONMENT
        "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0;LP_NUM_THREADS=0;MESA_SHADER_CACHE_DISABLE=true")
    endif()
  endif()
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(contact)
add_subdirectory(sim)
add_subdirectory(record)
add_subdirectory(mjcf)
add_subdirectory(plan)
add_subdirectory(render)
add_subdirectory(figures)
add_subdirectory(cli)
add_subdirectory(golden)
add_subdirectory(determinism)
add_subdirectory(mujoco)
add_subdirectory(bad)
if(FINGERGAIT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
