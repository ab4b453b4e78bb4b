# The MuJoCo export without MuJoCo: its forces, targets and model text (mjcf/src is private).
fingergait_add_test(mujoco_export_test.cpp LIBS fingergait::mjcf fingergait::record)
target_include_directories(mjcf_mujoco_export_test PRIVATE ${PROJECT_SOURCE_DIR}/mjcf/src)
# The mjcf sources' own tests, each file named after its source, in one executable.
fingergait_add_test_suite(units SOURCES grip_targets_test.cpp model_xml_test.cpp
  LIBS fingergait::mjcf)
target_include_directories(mjcf_units PRIVATE ${PROJECT_SOURCE_DIR}/mjcf/src)
