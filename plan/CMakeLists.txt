# fingergait::plan — roll-and-gait planning over the contact C-space (`fingergait plan`): its
# task (task.h; the task file read through record's field tables, record/yaml_fields.h), the
# search, and the plan's record (plan.yaml, plan.json).
fingergait_add_library(plan
  SOURCES
    src/finger_roll.cpp
    src/planner.cpp
    src/search.cpp
    src/search_initial.cpp
    src/search_periods.cpp
    src/search_regrasps.cpp
    src/search_rolls.cpp
    src/simulation_memo.cpp
    src/regrasp_path.cpp
    src/plan_record.cpp
    src/task_yaml.cpp
  DEPS
    fingergait::sim
    fingergait::record
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
