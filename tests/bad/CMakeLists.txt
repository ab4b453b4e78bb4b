# The bad inputs of cases.txt, each run through the fingergait program (README.md).
fingergait_add_test(bad_input_test.cpp LIBS fingergait_test_process PROGRAM)
# The cases of `fingergait sweep` run the Python package: the build tree's, for the
# interpreter it was built for (they are skipped where the package is not built).
if(FINGERGAIT_BUILD_PYTHON)
  add_dependencies(bad_bad_input_test fingergait_python)
  set_tests_properties(bad_bad_input_test PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FINGERGAIT_PYTHON=${Python3_EXECUTABLE};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
endif()
