# fingergait::plan — roll-and-gait planning over the contact C-space (`fingergait plan`).
fingergait_add_library(plan
  SOURCES
    src/finger_roll.cpp
    src/planner.cpp
  DEPS
    fingergait::sim)
