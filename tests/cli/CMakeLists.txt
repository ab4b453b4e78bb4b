# The command-line program, run as a child process: output formats and bad input.
fingergait_add_test(cli_test.cpp LIBS fingergait::core nlohmann_json::nlohmann_json
                    fingergait_test_process)
target_compile_definitions(cli_cli_test PRIVATE FINGERGAIT_EXE="$<TARGET_FILE:fingergait>")
add_dependencies(cli_cli_test fingergait)
# The program draws atlas.png through OSMesa, whose per-size framebuffer LeakSanitizer
# reports (tests/render/lsan.supp says why it is suppressed).
if(FINGERGAIT_SANITIZE)
  set_tests_properties(cli_cli_test PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
endif()
# Faults, signals and staged outputs of `fingergait run` (exit codes 3 and 130).
fingergait_add_test(run_faults_test.cpp LIBS fingergait::sim nlohmann_json::nlohmann_json
                    fingergait_test_process)
target_compile_definitions(cli_run_faults_test PRIVATE FINGERGAIT_EXE="$<TARGET_FILE:fingergait>")
add_dependencies(cli_run_faults_test fingergait)
if(FINGERGAIT_SANITIZE)
  set_tests_properties(cli_run_faults_test PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
endif()
