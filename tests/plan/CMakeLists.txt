# The planner's searches are the longest tests of the suite: the whole turns run as a
# second ctest entry, so that ctest -j runs the two halves side by side.
set(whole_turns "*FullTurn*:*LittleFriction*")
fingergait_add_test(planner_test.cpp LIBS fingergait::plan fingergait_test_support
  ARGS --gtest_filter=-${whole_turns})
# Under the sanitizers only the two 720° turns of the whole turns run (they take the period
# code through everything the others do, at a fraction of their searches' length).
if(FINGERGAIT_SANITIZE)
  set(whole_turns_run "*TwoFullTurns*")
else()
  set(whole_turns_run "${whole_turns}")
endif()
add_test(NAME plan_planner_whole_turns_test COMMAND plan_planner_test
  --gtest_filter=${whole_turns_run})
set_tests_properties(plan_planner_whole_turns_test PROPERTIES LABELS plan TIMEOUT 600)
# finger_roll.h is private to plan: its test sees plan/src.
fingergait_add_test(finger_roll_test.cpp LIBS fingergait::plan)
target_include_directories(plan_finger_roll_test PRIVATE ${PROJECT_SOURCE_DIR}/plan/src)
# regrasp_path.h is private to plan too.
fingergait_add_test(regrasp_path_test.cpp LIBS fingergait::plan)
target_include_directories(plan_regrasp_path_test PRIVATE ${PROJECT_SOURCE_DIR}/plan/src)
