# The GL test calls OpenGL itself, whose entry points come from libOSMesa; the PNG test
# reads images back with libpng directly.
fingergait_add_test(gl_context_test.cpp LIBS fingergait::render PkgConfig::OSMesa)
fingergait_add_test(egl_probe_test.cpp LIBS fingergait::render)
fingergait_add_test(png_writer_test.cpp LIBS fingergait::render PNG::PNG)
if(FINGERGAIT_SANITIZE)
  set_tests_properties(render_gl_context_test PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()
