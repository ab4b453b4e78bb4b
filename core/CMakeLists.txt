# fingergait::core — the vocabulary of every module (planar poses and twists with the frame
# convention, vectors, errors), curves, edge wrenches, exact force closure, FC-surfaces, contact
# modes and the C-space atlas.
fingergait_add_library(core
  SOURCES
    src/curve.cpp
    src/point_spline.cpp
    src/object_spec.cpp
    src/wrench.cpp
    src/holding_force.cpp
    src/friction_margin.cpp
    src/grip_force.cpp
    src/dense_simplex.cpp
    src/limit_scale.cpp
    src/exact_sign.cpp
    src/force_closure.cpp
    src/epsilon.cpp
    src/fc_surface.cpp
    src/grasp_modes.cpp
    src/atlas.cpp
    src/error.cpp
    src/io.cpp
    src/output_dir.cpp
    src/wrench_io.cpp
  DEPS Eigen3::Eigen
  PRIVATE_DEPS Threads::Threads)
