# The benchmarks: force-closure tests per second against the qhull and GLPK peers, and the
# atlas sweep in cells per second (see bench/README.md for the measured figures).
#
# The peers live in fingergait_test_support (tests/support/, with the example run once that
# the frame benchmark shares with tests/figures), which tests/CMakeLists.txt defines only when
# FINGERGAIT_BUILD_TESTS is on, so the benchmarks need the tests enabled too; without them
# they are skipped with a message rather than failing the configure.

# The frame export's peers (issue 26) need none of the test support: bench/peers/.
add_subdirectory(peers)

if(NOT TARGET fingergait_test_support)
  message(WARNING "fingergait_bench needs FINGERGAIT_BUILD_TESTS=ON (for the qhull and "
                  "GLPK peers in tests/support); skipping the benchmark")
  return()
endif()

add_executable(fingergait_bench fc_bench.cpp)
target_link_libraries(fingergait_bench PRIVATE fingergait::core fingergait_test_support
                      benchmark::benchmark)
fingergait_target_defaults(fingergait_bench)

# The simulator: the scenarios/ files that the tests and the CLI run too.
add_executable(fingergait_sim_bench sim_bench.cpp)
target_link_libraries(fingergait_sim_bench PRIVATE fingergait::sim fingergait::record fingergait_test_example
                      benchmark::benchmark)
fingergait_test_data(fingergait_sim_bench)
# gait.h is private to sim: the benchmark sees sim/src.
target_include_directories(fingergait_sim_bench PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
fingergait_target_defaults(fingergait_sim_bench)

# The gait transfer's path planner: the 120° example's transfers, read from its committed
# trajectory, the direct line and RRT-Connect.
add_executable(fingergait_gait_path_bench gait_path_bench.cpp)
target_link_libraries(fingergait_gait_path_bench PRIVATE fingergait::sim fingergait::record benchmark::benchmark)
fingergait_test_data(fingergait_gait_path_bench)
# gait_path.h is private to sim: the benchmark sees sim/src.
target_include_directories(fingergait_gait_path_bench PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
fingergait_target_defaults(fingergait_gait_path_bench)

# The frame export: frames per second at 960x720 with PNG encoding, and the whole 40-frame
# export of the 120° example (issue 4).
add_executable(fingergait_frames_bench frames_bench.cpp)
target_link_libraries(fingergait_frames_bench PRIVATE fingergait::figures fingergait::sim
                      fingergait_test_example benchmark::benchmark)
fingergait_target_defaults(fingergait_frames_bench)

# The planner (`fingergait plan`) on the shipped tasks of scenarios/tasks/ (issue 10).
add_executable(fingergait_plan_bench plan_bench.cpp)
target_link_libraries(fingergait_plan_bench PRIVATE fingergait::plan benchmark::benchmark)
fingergait_test_data(fingergait_plan_bench)
fingergait_target_defaults(fingergait_plan_bench)
