# The command-line program, run as a child process: output formats and bad input.
fingergait_add_test(cli_test.cpp LIBS fingergait::core nlohmann_json::nlohmann_json
                    fingergait_test_process)
target_compile_definitions(cli_cli_test PRIVATE FINGERGAIT_EXE="$<TARGET_FILE:fingergait>")
add_dependencies(cli_cli_test fingergait)
