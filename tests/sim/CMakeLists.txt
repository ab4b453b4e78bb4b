fingergait_add_test(sundials_test.cpp LIBS fingergait::sim)
fingergait_add_test(clearance_test.cpp LIBS fingergait::sim)
fingergait_add_test(hand_test.cpp LIBS fingergait::sim)
fingergait_add_test(rolling_test.cpp LIBS fingergait::sim)
fingergait_add_test(interference_test.cpp LIBS fingergait::sim)
fingergait_add_test(placement_test.cpp LIBS fingergait::sim)
fingergait_add_test(gait_test.cpp LIBS fingergait::sim)
fingergait_add_test(simulator_test.cpp LIBS fingergait::sim fingergait::record)
fingergait_add_test(simulator_slide_test.cpp LIBS fingergait::sim fingergait::record fingergait_test_support
                    fingergait_test_example)
fingergait_add_test(example_test.cpp LIBS fingergait::sim fingergait::record)
fingergait_add_test(gait_path_test.cpp LIBS fingergait::sim)
fingergait_add_test(event_test.cpp LIBS fingergait::sim)
fingergait_add_test(load_test.cpp LIBS fingergait::sim fingergait::record fingergait_test_support
                    fingergait_test_example)
fingergait_add_test(shipped_scenarios_test.cpp LIBS fingergait::sim fingergait::record
                    fingergait_test_support)
# The CVODE wrapper, the gait (gait.h, gait_path.h) and the all-pairs interference checker
# (interference_testing.h) are private to sim: their tests see
# sim/src.
foreach(test sim_sundials_test sim_gait_test sim_gait_path_test sim_interference_test)
  target_include_directories(${test} PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
endforeach()
# The small unit tests of sim, one file per source (phases/X.cpp: X_test.cpp), in one
# executable (sim_units); the phase runners (sim/src/phases) are private to sim.
fingergait_add_test_suite(units SOURCES grasp_test.cpp phase_context_test.cpp roll_test.cpp rolling_motion_test.cpp
                          slide_test.cpp trajectory_test.cpp
                          LIBS fingergait::sim fingergait_test_support)
target_include_directories(sim_units PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
