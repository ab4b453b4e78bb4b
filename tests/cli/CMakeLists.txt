# The command-line program, run as a child process: output formats and bad input; faults,
# signals and staged outputs of `fingergait run` (exit codes 3 and 130).
fingergait_add_test(cli_test.cpp PROGRAM LIBS fingergait::core nlohmann_json::nlohmann_json
                    fingergait_test_process)
fingergait_add_test(run_faults_test.cpp PROGRAM LIBS fingergait::record nlohmann_json::nlohmann_json
                    fingergait_test_process)
# `fingergait plan`: plan.yaml replayed by `run`, exit 4 and partial.yaml.
fingergait_add_test(plan_command_test.cpp PROGRAM LIBS fingergait::record nlohmann_json::nlohmann_json
                    fingergait_test_process)
# The run directory as its own record: scenario.yaml replayed, render from it, render --only.
fingergait_add_test(run_record_test.cpp PROGRAM LIBS fingergait::core fingergait_test_process)
# `fingergait compare` in time: the report, --json and --plot.
fingergait_add_test(compare_command_test.cpp PROGRAM LIBS nlohmann_json::nlohmann_json fingergait_test_process)
# The environment tier through the program: no GL context, a full medium (exit 5).
fingergait_add_test(environment_test.cpp PROGRAM LIBS fingergait_test_process)
# The error boundary of cli/errors.cpp: exit 2 for bad input, 5 for the environment, 1 for a
# broken invariant.
fingergait_add_test(errors_test.cpp LIBS fingergait::record)
target_sources(cli_errors_test PRIVATE ${PROJECT_SOURCE_DIR}/cli/errors.cpp)
target_include_directories(cli_errors_test PRIVATE ${PROJECT_SOURCE_DIR}/cli)
# `fingergait export --mujoco` and `--mujoco` on run and plan: the same files from all three.
fingergait_add_test(export_command_test.cpp PROGRAM LIBS fingergait_test_process)
# `fingergait view` and the view.html that run writes (--no-view).
fingergait_add_test(view_command_test.cpp PROGRAM LIBS fingergait_test_process)
