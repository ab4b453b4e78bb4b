set(core_test_libs fingergait::core fingergait_test_support)
fingergait_add_test(curve_test.cpp LIBS ${core_test_libs})
fingergait_add_test(exact_sign_test.cpp LIBS ${core_test_libs})
# The exact path's counter (core/src/exact_sign_testing.h), a private test hook.
target_include_directories(core_exact_sign_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
fingergait_add_test(force_closure_test.cpp LIBS ${core_test_libs})
fingergait_add_test(holding_force_test.cpp LIBS ${core_test_libs})
fingergait_add_test(friction_margin_test.cpp LIBS ${core_test_libs})
fingergait_add_test(grip_force_test.cpp LIBS ${core_test_libs})
fingergait_add_test(lp_agreement_test.cpp LIBS ${core_test_libs})
fingergait_add_test(fc_surface_test.cpp LIBS ${core_test_libs})
fingergait_add_test(grasp_modes_test.cpp LIBS ${core_test_libs})
fingergait_add_test(atlas_test.cpp LIBS ${core_test_libs})
fingergait_add_test(io_test.cpp LIBS ${core_test_libs})
fingergait_add_test(wrench_io_test.cpp LIBS ${core_test_libs})
fingergait_add_test(error_test.cpp LIBS fingergait::core)
fingergait_add_test(limit_scale_test.cpp LIBS ${core_test_libs})
# The small unit tests of core, one file per source, in one executable (core_units); the
# dense simplex (core/src/dense_simplex.h) is private to core.
fingergait_add_test_suite(units SOURCES dense_simplex_test.cpp epsilon_test.cpp object_spec_test.cpp output_dir_test.cpp
                          point_spline_test.cpp wrench_test.cpp LIBS ${core_test_libs})
target_include_directories(core_units PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
