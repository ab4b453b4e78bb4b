// An offscreen OpenGL context through OSMesa (Mesa's software rasteriser: llvmpipe on
// Debian), needing no display, no window system and no GPU. EGL's surfaceless platform is
// the alternative path for Mesa >= 25.1, which drops OSMesa; so far it is only probed
// (fingergait/render/egl_probe.h).
//
// The context owns its colour buffer: width x height RGBA8, with a 24-bit depth and 8-bit
// stencil buffer. The constructor asks for an OpenGL 3.3 (or newer) core profile through
// OSMesaCreateContextAttribs; if that fails it falls back to a compatibility context from
// OSMesaCreateContextExt (is_core_profile() tells which). OpenGL entry points come from
// libOSMesa itself (it exports the whole GL API), so callers include <GL/gl.h> with
// GL_GLEXT_PROTOTYPES and link PkgConfig::OSMesa; do not link libGL alongside it.
//
// Threads: OSMesa's current context is per thread; a context is used by one thread at a
// time. Leaks: Mesa 22's OSMesa never frees the internal framebuffer it makes for each
// distinct size (no API releases it); LeakSanitizer runs use tests/render/lsan.supp.
#pragma once

#include <memory>
#include <string>

#include "fingergait/render/image.h"

namespace fingergait {

class GlContext {
 public:
  // 1 <= width, height <= 16384. Throws std::invalid_argument for other sizes and
  // std::runtime_error when OSMesa creates no context at all.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(GlContext&&) noexcept;
  GlContext& operator=(GlContext&&) noexcept;

  // OSMesaMakeCurrent on this context's buffer; throws std::runtime_error on failure.
  void make_current();
  bool is_current() const;

  int width() const;
  int height() const;
  bool is_core_profile() const;
  // glGetString(GL_RENDERER) and glGetString(GL_VERSION); the context must be current.
  std::string renderer() const;
  std::string version() const;

  // glFinish, then glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE) of the bound read framebuffer,
  // flipped so that the image's first row is the top of the picture (GL's last row).
  // Throws std::logic_error when this context is not current and std::runtime_error on a
  // GL error.
  ImageRgba8 read_pixels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fingergait
