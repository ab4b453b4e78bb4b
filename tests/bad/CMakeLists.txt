# The bad inputs of cases.txt, each run through the fingergait program (README.md).
fingergait_add_test(bad_input_test.cpp LIBS fingergait_test_process PROGRAM)
