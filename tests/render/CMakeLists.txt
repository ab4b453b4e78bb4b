# The GL test calls OpenGL itself, whose entry points come from libOSMesa; the PNG test
# reads images back with libpng directly.
fingergait_add_test(gl_context_test.cpp LIBS fingergait::render PkgConfig::OSMesa)
fingergait_add_test(egl_probe_test.cpp LIBS fingergait::render)
fingergait_add_test(png_writer_test.cpp LIBS fingergait::render PNG::PNG)
fingergait_add_test(atlas_figure_test.cpp LIBS fingergait::render)
fingergait_add_test(renderer_test.cpp LIBS fingergait::render)
fingergait_add_test(frame_scene_test.cpp LIBS fingergait::render fingergait::sim)
fingergait_add_test(frames_test.cpp LIBS fingergait::render fingergait::sim)
if(FINGERGAIT_SANITIZE)
  set_tests_properties(render_gl_context_test render_renderer_test PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()
if(FINGERGAIT_SANITIZE)
  set_tests_properties(render_frames_test PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()
