# fingergait::mjcf — a run as a MuJoCo model (MJCF) and control sequence: model.xml, the
# planar scene with the pairs fingergait checks, and ctrl.csv, the joint targets that make
# the servos squeeze with the planned contact forces. Text only; no MuJoCo is linked here
# (tests/mujoco/ replays the exports in MuJoCo).
fingergait_add_library(mjcf
  SOURCES
    src/grip_targets.cpp
    src/model_xml.cpp
    src/mujoco_export.cpp
  DEPS
    fingergait::sim
    fingergait::core)
target_include_directories(fingergait_mjcf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
