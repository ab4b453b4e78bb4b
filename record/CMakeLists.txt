# fingergait::record — the file formats of runs and plans, over sim: scenario YAML (read field by
# field from one table per map, validated with the line of every field, pre-flighted for reach
# and interference, and written back; its field tables public, yaml_fields.h, for the documents
# that extend a scenario's, plan's task), trajectory.csv (written, read
# and turned back into rows), summary.json, the run directory, and the comparison of two
# trajectories in time. sim itself knows no file format: yaml-cpp and nlohmann-json are
# linked here.
fingergait_add_library(record
  SOURCES
    src/yaml_tree.cpp
    src/scenario_loader.cpp
    src/scenario_reach.cpp
    src/scenario_fields.cpp
    src/scenario_phases.cpp
    src/scenario_writer.cpp
    src/yaml_fields.cpp
    src/trajectory_csv.cpp
    src/compare.cpp
    src/summary.cpp
    src/run_record.cpp
  DEPS
    fingergait::sim
    fingergait::core
  PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)
