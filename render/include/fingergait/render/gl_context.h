// An offscreen OpenGL context needing no display, no window system and no GPU, through one
// of two backends of Mesa's software rasteriser (llvmpipe on Debian):
//
//  - OSMesa (the default): libOSMesa.so.8, loaded with dlopen when first needed, rendering
//    into a client buffer. Mesa 25.1 removed OSMesa.
//  - EGL's surfaceless platform (EGL_MESA_platform_surfaceless through
//    eglGetPlatformDisplayEXT): a context with no surface (EGL_KHR_surfaceless_context)
//    rendering into a framebuffer object this class owns, bound by make_current.
//
// GlBackend::automatic takes default_gl_backend() when that is set, else OSMesa when
// libOSMesa loads and makes a context, else EGL.
//
// The context owns its colour buffer: width x height RGBA8, with a 24-bit depth and 8-bit
// stencil buffer. OSMesa asks for an OpenGL 3.3 (or newer) core profile through
// OSMesaCreateContextAttribs and falls back to a compatibility context from
// OSMesaCreateContextExt (is_core_profile() tells which); EGL requires a 3.3+ core profile.
//
// GL entry points. The two backends dispatch GL calls differently (OSMesa through Mesa's
// libglapi, EGL through glvnd's libGLdispatch), so a GL function taken from the wrong one
// does not reach the current context. Code that draws takes every GL function from
// get_proc_address (OSMesaGetProcAddress or eglGetProcAddress) of the context it draws
// with, never from symbols linked at build time; the renderer does so (render/src/gl_functions.h).
//
// Threads: the current context is per thread; a context is used by one thread at a time.
// EGL contexts share one process-wide surfaceless display, initialised with the first and
// terminated with the last (egl_surfaceless_available() terminates it too: do not call it
// while an EGL GlContext exists). Leaks: Mesa 22's OSMesa never frees the internal
// framebuffer it makes for each distinct size (no API releases it); LeakSanitizer runs use
// tests/render/lsan.supp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "fingergait/core/error.h"
#include "fingergait/render/image.h"

namespace fingergait::render {

// OSMesa is loaded at run time (libOSMesa.so.8, or the library the environment variable
// FINGERGAIT_OSMESA_LIBRARY names), so a machine without it still draws through EGL.
enum class GlBackend { automatic, osmesa, egl };

// "automatic", "osmesa" or "egl".
const char* to_string(GlBackend backend);
// The inverse of to_string; nullopt for any other text.
std::optional<GlBackend> parse_gl_backend(std::string_view text);

// What GlBackend::automatic stands for in this process (every GlContext and Renderer made
// with it, the frame export's and figures' included): automatic (OSMesa, else EGL) until
// set. The command line's `--gl osmesa|egl` sets it before anything is drawn. Thread-safe.
void set_default_gl_backend(GlBackend backend);
GlBackend default_gl_backend();

// Loads what the first GlContext of `backend` (automatic: default_gl_backend()) would load
// first: libOSMesa and, through it, llvmpipe and LLVM (tens of milliseconds of relocations
// and LLVM's start-up), for osmesa and automatic; nothing for egl. Never throws: a library
// that does not load is reported by the GlContext that needs it. Thread-safe, and meant to
// run on a thread of its own while the caller reads its input, before the GlContext is made.
void preload_gl(GlBackend backend = GlBackend::automatic) noexcept;

class GlContext {
 public:
  using Proc = void (*)();
  static constexpr int kMaxSide = 16384;  // of a context, and of a Renderer's image

  // 1 <= width, height <= kMaxSide. Throws std::invalid_argument for other sizes and
  // EnvironmentError (fingergait/core/error.h, a std::runtime_error) when the backend (for
  // automatic: both) makes no context or lacks a GL function, with the reason.
  GlContext(int width, int height, GlBackend backend = GlBackend::automatic);
  ~GlContext();
  GlContext(GlContext&&) noexcept;
  GlContext& operator=(GlContext&&) noexcept;

  // OSMesaMakeCurrent on this context's buffer, or eglMakeCurrent with no surface and then
  // glBindFramebuffer of the context's framebuffer object; throws EnvironmentError on
  // failure.
  void make_current();
  // Whether this is the context this thread last made current (through make_current) and
  // it still is.
  bool is_current() const;

  // The backend in use: osmesa or egl, never automatic.
  GlBackend backend() const;
  int width() const;
  int height() const;
  bool is_core_profile() const;
  // A GL function of this context's backend (OSMesaGetProcAddress or eglGetProcAddress),
  // to be cast to its PFNGL...PROC type; nullptr when unknown. Valid for every context of
  // the same backend.
  Proc get_proc_address(const char* name) const;
  // glGetString(GL_RENDERER) and glGetString(GL_VERSION); the context must be current.
  std::string renderer() const;
  std::string version() const;

  // glFinish, then glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE) of the bound read framebuffer,
  // flipped so that the image's first row is the top of the picture (GL's last row).
  // Throws std::logic_error when this context is not current and std::runtime_error on a
  // GL error.
  ImageRgba8 read_pixels() const;

 public:
  struct Impl;  // public only for gl_context.cpp's bookkeeping

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace fingergait::render
