# fingergait::render — offscreen drawing and images. So far: the OSMesa GL context, the EGL
# surfaceless probe and the atomic PNG writer. GL entry points come from libOSMesa, so code
# that calls GL links PkgConfig::OSMesa (never libGL next to it).
fingergait_add_library(render
  SOURCES
    src/gl_context.cpp
    src/egl_probe.cpp
    src/png_writer.cpp
  PRIVATE_DEPS
    PkgConfig::OSMesa
    PkgConfig::EGL
    PNG::PNG
    Freetype::Freetype)
