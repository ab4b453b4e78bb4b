# The bad inputs of cases.txt, each run through the fingergait program (README.md).
fingergait_add_test(bad_input_test.cpp LIBS fingergait_test_process)
target_compile_definitions(bad_bad_input_test PRIVATE
  FINGERGAIT_EXE="$<TARGET_FILE:fingergait>" FINGERGAIT_BAD_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(bad_bad_input_test fingergait)
# One case draws atlas.png through OSMesa (tests/render/lsan.supp says why it is suppressed).
if(FINGERGAIT_SANITIZE)
  set_tests_properties(bad_bad_input_test PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
endif()
