#define EGL_NO_X11
#include "fingergait/render/egl_probe.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <sstream>
#include <string>

#include "egl_extensions.h"

namespace fingergait::render {

namespace {

using internal::has_extension;

// eglTerminate on scope exit.
struct DisplayGuard {
  EGLDisplay dpy = EGL_NO_DISPLAY;
  bool initialised = false;
  ~DisplayGuard() {
    if (initialised) eglTerminate(dpy);
  }
};

}  // namespace

bool egl_surfaceless_available() {
  // The client extensions (EGL_NO_DISPLAY) must offer the surfaceless platform.
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless") ||
      !has_extension(client, "EGL_EXT_platform_base")) {
    return false;
  }
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) return false;

  // Create, initialise and terminate the display.
  DisplayGuard guard;
  guard.dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (guard.dpy == EGL_NO_DISPLAY) return false;
  EGLint major = 0;
  EGLint minor = 0;
  guard.initialised = eglInitialize(guard.dpy, &major, &minor) == EGL_TRUE;
  return guard.initialised;
}

}  // namespace fingergait::render
