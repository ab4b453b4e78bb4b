# The MuJoCo export without MuJoCo: its forces, targets and model text (mjcf/src is private).
fingergait_add_test(mujoco_export_test.cpp LIBS fingergait::mjcf fingergait::record)
target_include_directories(mjcf_mujoco_export_test PRIVATE ${PROJECT_SOURCE_DIR}/mjcf/src)
