fingergait_add_test(scenario_test.cpp LIBS fingergait::record)
fingergait_add_test(scenario_slide_test.cpp LIBS fingergait::record fingergait_test_example)
fingergait_add_test(trajectory_csv_test.cpp LIBS fingergait::record)
fingergait_add_test(compare_test.cpp LIBS fingergait::record)
fingergait_add_test(summary_test.cpp LIBS fingergait::record)
# Older trajectory.csv layouts read back (tests/record/layouts: files from git history).
fingergait_add_test(trajectory_layouts_test.cpp LIBS fingergait::record)
