# MuJoCo as a judge of fingergait's runs: exports replayed in MuJoCo 2.2 (Debian's
# libmujoco-dev) by the protocol of mjcf/mujoco_export.h.
add_library(fingergait_mujoco_replay_lib STATIC replay.cpp)
target_link_libraries(fingergait_mujoco_replay_lib PUBLIC fingergait::sim mujoco::mujoco)
fingergait_target_defaults(fingergait_mujoco_replay_lib)
add_executable(fingergait_mujoco_replay replay_main.cpp)
target_link_libraries(fingergait_mujoco_replay PRIVATE fingergait_mujoco_replay_lib fingergait::record)
fingergait_target_defaults(fingergait_mujoco_replay)
fingergait_add_test(replay_test.cpp LIBS fingergait_mujoco_replay_lib fingergait::mjcf fingergait::plan
                    fingergait::record)
target_include_directories(mujoco_replay_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
