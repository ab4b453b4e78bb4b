// Tests render/src/gl_context.cpp's automatic choice on a machine without OSMesa: with the
// OSMesa library missing, GlBackend::automatic draws through EGL, and asking for OSMesa
// fails with a message naming the library. (Its own process: OSMesa is loaded once.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "fingergait/render/gl_context.h"
#include "fingergait/render/renderer.h"

namespace fingergait::render {
namespace {

class WithoutOsmesa : public ::testing::Environment {
 public:
  void SetUp() override {
    ::unsetenv("DISPLAY");
    ::setenv("FINGERGAIT_OSMESA_LIBRARY", "libfingergait-no-such-osmesa.so", 1);
  }
};
const auto* const kEnvironment = ::testing::AddGlobalTestEnvironment(new WithoutOsmesa);

TEST(GlFallback, AutomaticFallsBackToEgl) {
  GlContext ctx(64, 48);
  EXPECT_EQ(ctx.backend(), GlBackend::egl);
}

TEST(GlFallback, OsmesaAskedForByNameFailsClearly) {
  try {
    GlContext ctx(64, 48, GlBackend::osmesa);
    FAIL() << "OSMesa context without the library";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("libfingergait-no-such-osmesa.so"), std::string::npos)
        << e.what();
  }
}

TEST(GlFallback, RendererDrawsThroughEgl) {
  render::RendererOptions options;
  options.width = 80;
  options.height = 60;
  render::Renderer renderer(options);
  render::Scene scene;
  scene.background = {1, 1, 1, 1};
  scene.items.push_back(render::Disk{Vec2::Zero(), 0.5, {1, 0, 0, 1}});
  const ImageRgba8 image = renderer.draw(scene);
  const auto centre = image.at(40, 30);
  EXPECT_EQ(centre[0], 255);
  EXPECT_EQ(centre[1], 0);
  const auto corner = image.at(0, 0);
  EXPECT_EQ(corner[1], 255);
}

}  // namespace
}  // namespace fingergait::render
