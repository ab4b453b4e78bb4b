# fingergait::plan — roll-and-gait planning over the contact C-space (`fingergait plan`).
fingergait_add_library(plan
  SOURCES
    src/planner.cpp
  DEPS
    fingergait::sim)
