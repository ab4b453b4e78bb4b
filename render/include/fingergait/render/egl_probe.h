// Whether the EGL path (Mesa's surfaceless platform, no display) is usable on this machine.
// Kept apart from gl_context.cpp so that the EGL and OSMesa headers never meet in one
// translation unit.
#pragma once

namespace fingergait::render {

// True when the client extensions offer EGL_EXT_platform_base and
// EGL_MESA_platform_surfaceless and a surfaceless display initialises (it is terminated
// again before returning). Never throws.
bool egl_surfaceless_available();

}  // namespace fingergait::render
