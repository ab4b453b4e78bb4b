# Golden trajectories: each scenario of goldens.txt is run twice by the built fingergait
# (byte-identical trajectory.csv) and compared with its golden by `fingergait compare`.
fingergait_add_test(trajectory_test.cpp PROGRAM LIBS fingergait_test_process)
target_compile_definitions(golden_trajectory_test PRIVATE
  FINGERGAIT_GOLDEN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
