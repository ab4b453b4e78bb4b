# Golden trajectories: each scenario of goldens.txt is run twice by the built fingergait
# (byte-identical trajectory.csv) and compared with its golden by `fingergait compare`.
fingergait_add_test(trajectory_test.cpp LIBS fingergait_test_process)
target_compile_definitions(golden_trajectory_test PRIVATE
  FINGERGAIT_EXE="$<TARGET_FILE:fingergait>"
  FINGERGAIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FINGERGAIT_GOLDEN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(golden_trajectory_test fingergait)
if(FINGERGAIT_SANITIZE)
  set_tests_properties(golden_trajectory_test PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
endif()
