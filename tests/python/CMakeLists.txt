# The Python package's pytest suite (Debian's python3-pytest), run against the build tree's
# package (PYTHONPATH=${PROJECT_BINARY_DIR}/python) and compared with the built fingergait.
add_test(NAME python_bindings
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_bindings PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FINGERGAIT_PYTHON=${Python3_EXECUTABLE};FINGERGAIT_EXE=$<TARGET_FILE:fingergait>;FINGERGAIT_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
  LABELS python TIMEOUT 600)
fingergait_test_cost(python_bindings)
