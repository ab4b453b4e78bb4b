fingergait_add_test(planner_test.cpp LIBS fingergait::plan fingergait_test_support)
