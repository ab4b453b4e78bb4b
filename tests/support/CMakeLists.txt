# Independent references for tests and benchmarks: the GLPK LP test, the qhull hull test,
# an exact rational Definition 3.1, and seeded random grasps; and the fixtures they share.
#
# The library uses only core's public headers (types.h is header-only), never core's
# implementation, so the oracles stay independent of the code they check.
add_library(fingergait_test_support STATIC
  lp_force_closure.cpp
  qhull_force_closure.cpp
  exact_oracle.cpp
  random_grasps.cpp
  self_overlap.cpp)
target_include_directories(fingergait_test_support PUBLIC
  ${PROJECT_SOURCE_DIR}/tests
  ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(fingergait_test_support
  PUBLIC Eigen3::Eigen
  PRIVATE fingergait_glpk Qhull::qhull_r fingergait_gmp)
fingergait_target_defaults(fingergait_test_support)

# The source tree's and the built program's paths (test_paths.h), compiled here alone.
add_library(fingergait_test_paths STATIC test_paths.cpp)
target_include_directories(fingergait_test_paths PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fingergait_test_paths PRIVATE
  FINGERGAIT_SOURCE_DIR_PATH="${PROJECT_SOURCE_DIR}"
  FINGERGAIT_EXE_PATH="$<TARGET_FILE:fingergait>")
fingergait_target_defaults(fingergait_test_paths)

# Running the fingergait program from tests (tests/cli, tests/golden).
add_library(fingergait_test_process STATIC subprocess.cpp)
target_include_directories(fingergait_test_process PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fingergait_test_process PUBLIC GTest::gtest)
fingergait_target_defaults(fingergait_test_process)

# The 120° example run once per process (tests/figures/frames_test, bench/frames_bench), and
# its hand with all three fingers on the ellipse (the slide tests and benchmark).
add_library(fingergait_test_example STATIC example_run.cpp three_fingers_on_ellipse.cpp)
target_include_directories(fingergait_test_example PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fingergait_test_example PUBLIC fingergait::sim fingergait::record)
fingergait_test_data(fingergait_test_example)
fingergait_target_defaults(fingergait_test_example)

# The checks every planned task gets (plan_checks.h): the replay judged row by row by the
# LP force-closure and self-overlap references above (tests/plan).
add_library(fingergait_test_plan_checks STATIC plan_checks.cpp)
target_include_directories(fingergait_test_plan_checks PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fingergait_test_plan_checks
  PUBLIC fingergait::plan fingergait::sim GTest::gtest
  PRIVATE fingergait::record fingergait_test_support)
fingergait_target_defaults(fingergait_test_plan_checks)

# Reading PNGs back in tests (tests/render, tests/figures), apart from render/'s writer.
add_library(fingergait_test_png STATIC read_png.cpp)
target_include_directories(fingergait_test_png PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fingergait_test_png PUBLIC fingergait::render PRIVATE PNG::PNG GTest::gtest)
fingergait_target_defaults(fingergait_test_png)

# The oracles checked against hand cases and against each other.
add_executable(support_test support_test.cpp)
target_link_libraries(support_test PRIVATE fingergait_test_support GTest::gtest
                      GTest::gtest_main)
fingergait_target_defaults(support_test)
add_test(NAME support_test COMMAND support_test)
set_tests_properties(support_test PROPERTIES LABELS "support" TIMEOUT 600)
fingergait_test_cost(support_test)
