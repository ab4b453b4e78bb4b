# Independent references for tests and benchmarks: the GLPK LP test, the qhull hull test,
# an exact rational Definition 3.1, and seeded random grasps.
add_library(fingergait_test_support STATIC placeholder.cpp)
target_include_directories(fingergait_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fingergait_test_support PUBLIC fingergait::core)
