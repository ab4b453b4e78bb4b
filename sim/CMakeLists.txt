# fingergait::sim — the hand and its kinematics, rolling under CVODE (RAII owners of the
# SUNDIALS objects with a small wrapper), Box2D interference, gaits (placement, the checked
# motion, the transfer's path planner on OMPL, private: no OMPL type in the public headers),
# the slide, the simulator and its trajectory rows. Physics only: the file formats are
# record/'s.
fingergait_add_library(sim
  SOURCES
    src/sundials.cpp
    src/clearance.cpp
    src/hand.cpp
    src/interference.cpp
    src/rolling.cpp
    src/event.cpp
    src/trajectory.cpp
    src/grasp.cpp
    src/load.cpp
    src/placement.cpp
    src/gait.cpp
    src/gait_path.cpp
    src/simulator.cpp
    src/phases/phase_context.cpp
    src/phases/rolling_motion.cpp
    src/phases/roll.cpp
    src/phases/slide.cpp
    src/phases/gait.cpp
  DEPS
    fingergait::contact
    fingergait::core
    SUNDIALS::cvode_shared
    SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared
    SUNDIALS::sunlinsoldense_shared
  PRIVATE_DEPS box2d::box2d fingergait_ompl)
# The phase runners (src/phases/) include sim's private headers by name.
target_include_directories(fingergait_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
