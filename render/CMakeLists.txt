# fingergait::render — offscreen drawing and images: the frames of a run (frame_scene,
# frames: built from trajectory rows, never from the integrator), scenes and their renderer (OpenGL
# through OSMesa or EGL, labels through FreeType), the GL context, the EGL surfaceless probe,
# the atomic PNG writer, and the C-space figures, one file each (fig2_two_fingers.cpp …
# fig7_cspace.cpp) over what they share (figure_common.h). GL entry points come from the
# context's backend (libOSMesa, opened at run time, or EGL), so nothing links libGL or needs
# OSMesa's headers.
fingergait_add_library(render
  SOURCES
    src/gl_context.cpp
    src/egl_probe.cpp
    src/png_writer.cpp
    src/scene.cpp
    src/renderer.cpp
    src/text.cpp
    src/figure_common.cpp
    src/atlas_figure.cpp
    src/fig2_two_fingers.cpp
    src/fig4_slice.cpp
    src/fig6_volume.cpp
    src/fig7_cspace.cpp
    src/compare_plot.cpp
    src/frame_scene.cpp
    src/frames.cpp
    src/run_figures.cpp
  DEPS
    fingergait::core
    fingergait::sim
    fingergait::record
  PRIVATE_DEPS
    fingergait_gl_headers
    ${CMAKE_DL_LIBS}
    PkgConfig::EGL
    PNG::PNG
    Freetype::Freetype)
