# fingergait::render — offscreen drawing and images: the frames of a run (frame_scene,
# frames: built from trajectory rows, never from the integrator), scenes and their renderer (OpenGL
# through OSMesa, labels through FreeType), the OSMesa GL context, the EGL surfaceless probe
# and the atomic PNG writer. GL entry points come from libOSMesa, so code that calls GL
# links PkgConfig::OSMesa (never libGL next to it).
fingergait_add_library(render
  SOURCES
    src/gl_context.cpp
    src/egl_probe.cpp
    src/png_writer.cpp
    src/scene.cpp
    src/renderer.cpp
    src/text.cpp
    src/atlas_figure.cpp
    src/frame_scene.cpp
    src/frames.cpp
  DEPS
    fingergait::core
    fingergait::sim
  PRIVATE_DEPS
    PkgConfig::OSMesa
    PkgConfig::EGL
    PNG::PNG
    Freetype::Freetype)
