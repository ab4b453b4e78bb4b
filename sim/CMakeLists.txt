# fingergait::sim — the hand and its kinematics, rolling under CVODE (RAII owners of the
# SUNDIALS objects with a small wrapper), Box2D interference, gaits (placement, the checked
# motion, the transfer's path planner on OMPL, private: no OMPL type in the public headers),
# scenarios, trajectories, summary.json and their comparison.
fingergait_add_library(sim
  SOURCES
    src/sundials.cpp
    src/clearance.cpp
    src/hand.cpp
    src/interference.cpp
    src/rolling.cpp
    src/trajectory.cpp
    src/grasp.cpp
    src/placement.cpp
    src/gait.cpp
    src/gait_path.cpp
    src/simulator.cpp
    src/slide.cpp
    src/yaml_tree.cpp
    src/scenario_loader.cpp
    src/scenario_reach.cpp
    src/scenario_fields.cpp
    src/scenario_phases.cpp
    src/scenario_writer.cpp
    src/compare.cpp
    src/summary.cpp
    src/run_record.cpp
  DEPS
    fingergait::contact
    fingergait::core
    SUNDIALS::cvode_shared
    SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared
    SUNDIALS::sunlinsoldense_shared
  PRIVATE_DEPS box2d::box2d yaml-cpp fingergait_ompl nlohmann_json::nlohmann_json)
