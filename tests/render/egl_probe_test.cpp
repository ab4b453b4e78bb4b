// Tests that the EGL surfaceless platform, the later alternative to OSMesa, is usable here.
#include "fingergait/render/egl_probe.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace fingergait::render {
namespace {

TEST(EglProbe, SurfacelessPlatformInitialises) {
  unsetenv("DISPLAY");
  // Debian 12's libegl-mesa0 provides EGL_MESA_platform_surfaceless through llvmpipe.
  EXPECT_TRUE(egl_surfaceless_available());
  // A second probe after the first terminated its display.
  EXPECT_TRUE(egl_surfaceless_available());
}

}  // namespace
}  // namespace fingergait::render
