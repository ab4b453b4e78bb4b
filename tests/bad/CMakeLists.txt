# The bad inputs of cases.txt, each run through the fingergait program (README.md).
fingergait_add_test(bad_input_test.cpp LIBS fingergait_test_process PROGRAM)
target_compile_definitions(bad_bad_input_test PRIVATE
  FINGERGAIT_BAD_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
