fingergait_add_test(scenario_test.cpp LIBS fingergait::record)
fingergait_add_test(scenario_slide_test.cpp LIBS fingergait::record fingergait_test_example)
fingergait_add_test(trajectory_csv_test.cpp LIBS fingergait::record)
fingergait_add_test(compare_test.cpp LIBS fingergait::record)
fingergait_add_test(summary_test.cpp LIBS fingergait::record)
# Older trajectory.csv layouts read back (tests/record/layouts: files from git history).
fingergait_add_test(trajectory_layouts_test.cpp LIBS fingergait::record)
# The record sources' own tests, each file named after its source (tests mirror sources), in
# one executable; yaml_tree.h, scenario_loader.h and scenario_fields.h are private to record.
fingergait_add_test_suite(units SOURCES
  yaml_tree_test.cpp
  yaml_fields_test.cpp
  run_record_test.cpp
  scenario_fields_test.cpp
  scenario_loader_test.cpp
  scenario_phases_test.cpp
  scenario_reach_test.cpp
  scenario_writer_test.cpp
  LIBS fingergait::record fingergait_test_support fingergait_test_example)
target_include_directories(record_units PRIVATE ${PROJECT_SOURCE_DIR}/record/src)
