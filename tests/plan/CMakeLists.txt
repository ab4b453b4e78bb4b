fingergait_add_test(planner_test.cpp LIBS fingergait::plan fingergait_test_support)
# finger_roll.h is private to plan: its test sees plan/src.
fingergait_add_test(finger_roll_test.cpp LIBS fingergait::plan)
target_include_directories(plan_finger_roll_test PRIVATE ${PROJECT_SOURCE_DIR}/plan/src)
# regrasp_path.h is private to plan too.
fingergait_add_test(regrasp_path_test.cpp LIBS fingergait::plan)
target_include_directories(plan_regrasp_path_test PRIVATE ${PROJECT_SOURCE_DIR}/plan/src)
