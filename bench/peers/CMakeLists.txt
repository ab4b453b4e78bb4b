# The peers of the frame export (issue 26, bench/README.md): MuJoCo 2.2's renderer drawing the
# same 40 frames from the run's MuJoCo export, timed against `fingergait render` by
# bench/frames_peers.py (with bench/peers/matplotlib_frames.py). Built on demand only:
#   cmake --build build --target fingergait_mujoco_frames
add_executable(fingergait_mujoco_frames EXCLUDE_FROM_ALL mujoco_frames.cpp)
target_link_libraries(fingergait_mujoco_frames PRIVATE mujoco::mujoco PNG::PNG Threads::Threads
                      ${CMAKE_DL_LIBS})
fingergait_target_defaults(fingergait_mujoco_frames)
