# The GL test calls OpenGL itself, linking the entry points from libOSMesa, so it is built
# only where libOSMesa is installed (the library itself never links it). The PNG test reads
# images back with libpng directly.
find_library(OSMESA_LIBRARY NAMES OSMesa libOSMesa.so.8)
if(OSMESA_LIBRARY)
  fingergait_add_test(gl_context_test.cpp LIBS fingergait::render ${OSMESA_LIBRARY})
  # The renderer's Shader (render/src/gl_shader.h), a private header.
  target_include_directories(render_gl_context_test PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
else()
  message(STATUS "fingergait: no libOSMesa; render_gl_context_test is not built")
endif()
fingergait_add_test(egl_probe_test.cpp LIBS fingergait::render)
fingergait_add_test(png_writer_test.cpp LIBS fingergait::render fingergait_test_png)
fingergait_add_test(renderer_test.cpp LIBS fingergait::render)
# Both GL backends; GL functions come from GlContext::get_proc_address, so no GL library.
fingergait_add_test(gl_backend_test.cpp LIBS fingergait::render)
fingergait_add_test(gl_fallback_test.cpp LIBS fingergait::render)
if(FINGERGAIT_SANITIZE)
  set_tests_properties(render_gl_context_test render_renderer_test PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;LP_NUM_THREADS=0")
  # With both backends in one process, Mesa's EGL driver keeps 224 bytes that LeakSanitizer
  # attributes to no module (so no suppression can name them); leak checking is off for
  # this one test, address and undefined-behaviour checking stay on.
  set_tests_properties(render_gl_backend_test render_gl_fallback_test PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# A build-time check that render/ needs no OSMesa headers (Mesa >= 25.1 has none): the GL
# context is compiled again with an include directory whose GL/osmesa.h is an #error.
add_library(render_no_osmesa_headers_check OBJECT ${PROJECT_SOURCE_DIR}/render/src/gl_context.cpp)
target_include_directories(render_no_osmesa_headers_check BEFORE PRIVATE
                           ${CMAKE_CURRENT_SOURCE_DIR}/no_osmesa_headers)
target_link_libraries(render_no_osmesa_headers_check PRIVATE fingergait::render fingergait_gl_headers
                      PkgConfig::EGL)
target_include_directories(render_no_osmesa_headers_check PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
fingergait_target_defaults(render_no_osmesa_headers_check)

# Unit tests of render/src, one file per source, in one executable (render_units): the
# private headers come from render/src. The renderer thread's tests draw through one GL
# context (its Renderer), so the sanitizers get the GL tests' environment.
fingergait_add_test_suite(units
  SOURCES
    frame_target_test.cpp
    gl_pipeline_test.cpp
    renderer_thread_test.cpp
    scene_batch_test.cpp
    scene_test.cpp
    tessellator_test.cpp
    text_test.cpp
  LIBS fingergait::render)
target_include_directories(render_units PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
if(FINGERGAIT_SANITIZE)
  set_tests_properties(render_units PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;LP_NUM_THREADS=0")
endif()
