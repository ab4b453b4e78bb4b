# fingergait::render — offscreen drawing and images, over core alone: the abstract scene
# (scene.h) and its renderer (OpenGL through OSMesa or EGL: the facade renderer.cpp, a
# scene's batch scene_batch.cpp, shapes tessellated in tessellator.cpp, the framebuffers and
# read-back frame_target.cpp, the shader and GL state gl_pipeline.cpp, the GL entry points
# gl_functions.cpp; labels through FreeType), the GL context, the EGL surfaceless probe and the
# atomic PNG writer. What is drawn — the frames of a run, the C-space figures, the compare
# plot — is figures/'s. GL entry points come from the context's backend (libOSMesa, opened at
# run time, or EGL), so nothing links libGL or needs OSMesa's headers.
fingergait_add_library(render
  SOURCES
    src/gl_context.cpp
    src/egl_probe.cpp
    src/png_writer.cpp
    src/scene.cpp
    src/renderer.cpp
    src/scene_batch.cpp
    src/tessellator.cpp
    src/frame_target.cpp
    src/gl_pipeline.cpp
    src/gl_functions.cpp
    src/renderer_thread.cpp
    src/text.cpp
  DEPS
    fingergait::core
  PRIVATE_DEPS
    fingergait_gl_headers
    ${CMAKE_DL_LIBS}
    PkgConfig::EGL
    PNG::PNG
    Freetype::Freetype)
