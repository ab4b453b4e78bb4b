# MuJoCo as a judge of fingergait's runs: exports replayed in MuJoCo 2.2 (Debian's
# libmujoco-dev) by the protocol of mjcf/mujoco_export.h.
add_library(fingergait_mujoco_replay_lib STATIC replay.cpp)
target_link_libraries(fingergait_mujoco_replay_lib PUBLIC fingergait::sim mujoco::mujoco)
fingergait_target_defaults(fingergait_mujoco_replay_lib)
# The replay as a tool (fingergait_mujoco_replay OUT RUNDIR [TRACE]), built on demand:
# cmake --build BUILD --target fingergait_mujoco_replay.
add_executable(fingergait_mujoco_replay EXCLUDE_FROM_ALL replay_main.cpp)
target_link_libraries(fingergait_mujoco_replay PRIVATE fingergait_mujoco_replay_lib fingergait::record)
fingergait_target_defaults(fingergait_mujoco_replay)
fingergait_add_test(replay_test.cpp LIBS fingergait_mujoco_replay_lib fingergait::mjcf fingergait::plan
                    fingergait::record)
target_include_directories(mujoco_replay_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Under the sanitizers the runs that need a plan first (the planner's searches are checked
# by tests/plan) are left to the Release build; the export and the replay are the same code.
if(FINGERGAIT_SANITIZE)
  set_tests_properties(mujoco_replay_test PROPERTIES ENVIRONMENT
    "GTEST_FILTER=*Example*:*SlideScenario*:*Friction005*")
endif()
