# The planner's searches are the longest tests of the suite: they run as four ctest entries
# (the whole turns, the searches that choose their initial grasps, the superellipse, the
# rest), so that ctest -j runs them side by side.
set(whole_turns "*FullTurn*:*LittleFriction*")
set(chosen_grasps "*WithoutAnInitialGrasp*:*PointsFile*:*ChoosesTheInitialGrasp*:*ChoosesAGraspOfEveryFinger*:*FrictionMargin*:*ALoad*")
set(superellipse "*Superellipse*")
fingergait_add_test(planner_test.cpp LIBS fingergait::plan fingergait_test_plan_checks
  ARGS --gtest_filter=-${whole_turns}:${chosen_grasps}:${superellipse})
# Under the sanitizers only the two 720° turns of the whole turns run (they take the period
# code through everything the others do, at a fraction of their searches' length).
# The four-finger disk's 720° (ChoosesAGraspOfEveryFinger) is left to the Release build too:
# its 12,000 rows, each checked by the LP, are a third of the sanitizers' planner time, and the
# other chosen grasps take the same code.
if(FINGERGAIT_SANITIZE)
  set(whole_turns "*TwoFullTurns*")
  set(chosen_grasps "*WithoutAnInitialGrasp*:*PointsFile*:*ChoosesTheInitialGrasp*:*FrictionMargin*:*ALoad*")
endif()
foreach(group whole_turns chosen_grasps superellipse)
  add_test(NAME plan_planner_${group}_test COMMAND plan_planner_test --gtest_filter=${${group}})
  set_tests_properties(plan_planner_${group}_test PROPERTIES LABELS plan TIMEOUT 600)
  fingergait_test_cost(plan_planner_${group}_test)
endforeach()
# The hidden tasks of issue 25 (hidden/): planned with the defaults and checked row by row,
# their own ctest entry so that ctest -j runs them beside the others; in the Release build
# only (their searches, each row checked by the LP, would take minutes under the sanitizers).
# The three that plan for longest (2 to 6 s each) are an entry of their own, so that the
# two halves can run side by side.
if(NOT FINGERGAIT_SANITIZE)
  set(long_hidden "*superellipse_five_fingers_360:*disk_five_fingers_minus720:*cam_five_fingers_minus240")
  fingergait_add_test(hidden_tasks_test.cpp LIBS fingergait::plan fingergait_test_plan_checks
                      ARGS --gtest_filter=-${long_hidden})
  add_test(NAME plan_hidden_long_tasks_test COMMAND plan_hidden_tasks_test
           --gtest_filter=${long_hidden})
  set_tests_properties(plan_hidden_tasks_test plan_hidden_long_tasks_test PROPERTIES LABELS plan
                       TIMEOUT 600)
  fingergait_test_cost(plan_hidden_tasks_test)
  fingergait_test_cost(plan_hidden_long_tasks_test)
endif()
# The task file (task.h), read through record's field tables.
fingergait_add_test(task_yaml_test.cpp LIBS fingergait::plan)
# finger_roll.h is private to plan: its test sees plan/src.
fingergait_add_test(finger_roll_test.cpp LIBS fingergait::plan)
target_include_directories(plan_finger_roll_test PRIVATE ${PROJECT_SOURCE_DIR}/plan/src)
# regrasp_path.h is private to plan too.
fingergait_add_test(regrasp_path_test.cpp LIBS fingergait::plan)
target_include_directories(plan_regrasp_path_test PRIVATE ${PROJECT_SOURCE_DIR}/plan/src)
# The search's moves (moves.h, search.h) are private to plan as well.
fingergait_add_test(moves_test.cpp LIBS fingergait::plan fingergait_test_support)
target_include_directories(plan_moves_test PRIVATE ${PROJECT_SOURCE_DIR}/plan/src)
# The plan sources' own tests, each file named after its source, in one executable; the
# search's headers are private to plan.
fingergait_add_test_suite(units SOURCES
  plan_record_test.cpp
  search_test.cpp
  search_initial_test.cpp
  search_periods_test.cpp
  search_regrasps_test.cpp
  search_rolls_test.cpp
  simulation_memo_test.cpp
  LIBS fingergait::plan fingergait_test_support fingergait_test_example nlohmann_json::nlohmann_json)
target_include_directories(plan_units PRIVATE ${PROJECT_SOURCE_DIR}/plan/src)
