// Tests the two GL backends of GlContext and Renderer, OSMesa and EGL's surfaceless
// platform: each makes a context with no DISPLAY, clears and reads back through GL functions
// of its own backend (GlContext::get_proc_address), and both draw the same scene to the same
// bytes. Tolerance: none. Both are Mesa's llvmpipe of one Mesa build, running the same
// shader on the same triangles, so the images are required to be identical; the test prints
// the largest channel difference when they are not.
//
// Known issue (FINGERGAIT_SANITIZE builds): BothRenderersDrawTheSameBytes, which draws with
// both backends in one process, ends with 224 bytes of *indirect* leaks (4 x 56 B, allocated
// from an unloaded or JIT module, so no stack to suppress by name) under the libOSMesa
// framebuffer leaks that lsan.supp suppresses. Not yet resolved.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "fingergait/render/gl_context.h"
#include "fingergait/render/renderer.h"
#include "fingergait/render/scene.h"

namespace fingergait::render {
namespace {

class Headless : public ::testing::TestWithParam<GlBackend> {
 protected:
  void SetUp() override {
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
  }
};

template <typename Fn>
Fn gl_fn(const GlContext& gl, const char* name) {
  const auto fn = reinterpret_cast<Fn>(gl.get_proc_address(name));
  if (fn == nullptr) throw std::runtime_error(std::string("no ") + name);
  return fn;
}

TEST_P(Headless, ClearsAndReadsBackWithItsOwnGlFunctions) {
  GlContext gl(64, 48, GetParam());
  EXPECT_EQ(gl.backend(), GetParam());
  EXPECT_FALSE(gl.is_current());
  gl.make_current();
  ASSERT_TRUE(gl.is_current());
  EXPECT_TRUE(gl.is_core_profile());
  std::printf("%s: GL_RENDERER %s, GL_VERSION %s\n", to_string(gl.backend()), gl.renderer().c_str(),
              gl.version().c_str());

  const auto clear_color = gl_fn<decltype(&::glClearColor)>(gl, "glClearColor");
  const auto clear = gl_fn<decltype(&::glClear)>(gl, "glClear");
  const auto get_error = gl_fn<decltype(&::glGetError)>(gl, "glGetError");
  clear_color(0.2f, 0.4f, 0.6f, 1.0f);
  clear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(get_error(), static_cast<GLenum>(GL_NO_ERROR));
  const ImageRgba8 image = gl.read_pixels();
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 48);
  for (const int i : {0, 64 * 24 + 32, 64 * 48 - 1}) {
    const std::uint8_t* p = image.pixels.data() + 4 * i;
    EXPECT_NEAR(p[0], 51, 1) << i;
    EXPECT_NEAR(p[1], 102, 1) << i;
    EXPECT_NEAR(p[2], 153, 1) << i;
    EXPECT_EQ(p[3], 255) << i;
  }
}

std::string backend_name(const ::testing::TestParamInfo<GlBackend>& param) {
  return to_string(param.param);
}

INSTANTIATE_TEST_SUITE_P(Backends, Headless, ::testing::Values(GlBackend::osmesa, GlBackend::egl),
                         backend_name);

TEST(GlBackend, ParsesAndPrintsNames) {
  for (const GlBackend b : {GlBackend::automatic, GlBackend::osmesa, GlBackend::egl}) {
    EXPECT_EQ(parse_gl_backend(to_string(b)), b);
  }
  EXPECT_FALSE(parse_gl_backend("glx").has_value());
  EXPECT_FALSE(parse_gl_backend("").has_value());
}

TEST(GlBackend, AutomaticPrefersOsmesa) {
  unsetenv("DISPLAY");
  GlContext gl(8, 8);
  EXPECT_EQ(gl.backend(), GlBackend::osmesa);
}

TEST(GlBackend, AutomaticFollowsTheProcessDefault) {
  unsetenv("DISPLAY");
  EXPECT_EQ(default_gl_backend(), GlBackend::automatic);
  set_default_gl_backend(GlBackend::egl);
  const GlContext egl(8, 8);
  render::Renderer renderer(render::RendererOptions{16, 16, 1});
  set_default_gl_backend(GlBackend::automatic);
  EXPECT_EQ(egl.backend(), GlBackend::egl);
  EXPECT_EQ(renderer.draw(render::Scene{}).pixels.size(), 16u * 16u * 4u);
  EXPECT_EQ(GlContext(8, 8).backend(), GlBackend::osmesa);
}

TEST(GlBackend, RejectsBadSizesOnEitherBackend) {
  EXPECT_THROW(GlContext(0, 8, GlBackend::egl), std::invalid_argument);
  EXPECT_THROW(GlContext(8, 16385, GlBackend::osmesa), std::invalid_argument);
}

// Shapes of every kind, opaque and translucent, strokes with joins, disks with outlines and
// a label, over a translucent background (the un-premultiply path).
render::Scene test_scene() {
  using namespace render;
  Scene scene;
  scene.view = View{-2.0, 2.0, -1.5, 1.5};
  scene.background = Color{0.95f, 0.9f, 0.8f, 0.75f};
  scene.items.push_back(FilledPolygon{
      {Vec2(-1.5, -1.0), Vec2(1.2, -1.1), Vec2(1.4, 0.2), Vec2(0.1, 1.2), Vec2(-1.3, 0.4)},
      Color{0.2f, 0.5f, 0.8f, 1.0f},
      Color{0, 0, 0, 1},
      2.5});
  scene.items.push_back(
      FilledPolygon{{Vec2(0.0, 0.0), Vec2(1.0, -0.4), Vec2(1.8, 0.9), Vec2(-0.2, 1.3)},
                    Color{0.9f, 0.2f, 0.1f, 0.5f},
                    {},
                    0.0});
  for (int k = 0; k < 5; ++k) {
    const double a = 0.7 * k;
    const Vec2 base(-1.6 + 0.7 * k, -1.3);
    const Vec2 knee = base + Vec2(0.3 * std::cos(a), 0.6);
    const Vec2 tip = knee + Vec2(0.4 * std::sin(a), 0.5);
    // Built in place: GCC 12 at -O2 misreads moving a braced temporary into the variant
    // (a -Wmaybe-uninitialized false positive).
    scene.items.emplace_back(std::in_place_type<Polyline>, std::vector<Vec2>{base, knee, tip},
                             Color{0.3f, 0.3f, 0.3f, 1.0f}, 8.0, false);
    scene.items.emplace_back(std::in_place_type<Polyline>,
                             std::vector<Vec2>{tip, knee, base + Vec2(0.2, 0.0)},
                             Color{0.1f, 0.7f, 0.2f, 0.6f}, 5.0, k % 2 == 0);
    scene.items.emplace_back(std::in_place_type<Disk>, knee, 0.05, Color{1, 1, 1, 1},
                             Color{0, 0, 0, 1}, 1.5);
    scene.items.emplace_back(std::in_place_type<Disk>, tip, 0.09, Color{0.9f, 0.6f, 0.2f, 0.7f},
                             Color{0, 0, 0, 1}, 1.5);
  }
  scene.items.push_back(Label{12.0, 30.0, "t = 1.25 s  EGL / OSMesa", 20.0, Color{0, 0, 0, 1}});
  return scene;
}

// The number of differing channels; the largest difference goes to *max_diff.
std::size_t differences(const ImageRgba8& a, const ImageRgba8& b, int* max_diff) {
  std::size_t n = 0;
  *max_diff = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const int d = std::abs(int{a.pixels[i]} - int{b.pixels[i]});
    if (d != 0) ++n;
    if (d > *max_diff) *max_diff = d;
  }
  return n;
}

TEST(GlBackend, BothRenderersDrawTheSameBytes) {
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  for (const int samples : {4, 1}) {
    render::RendererOptions options;
    options.width = 320;
    options.height = 240;
    options.samples = samples;
    options.backend = GlBackend::osmesa;
    render::Renderer osmesa(options);
    options.backend = GlBackend::egl;
    render::Renderer egl(options);

    // Interleaved on one thread: each draw must use its own backend's GL functions.
    const render::Scene scene = test_scene();
    const ImageRgba8 a = osmesa.draw(scene);
    const ImageRgba8 b = egl.draw(scene);
    const ImageRgba8 a2 = osmesa.draw(scene);
    const ImageRgba8 b2 = egl.draw(scene);
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    int max_diff = 0;
    const std::size_t n = differences(a, b, &max_diff);
    std::printf("samples %d: %zu of %zu channels differ, by at most %d\n", samples, n,
                a.pixels.size(), max_diff);
    EXPECT_EQ(n, 0u) << "samples " << samples;
    EXPECT_EQ(a.pixels, a2.pixels);
    EXPECT_EQ(b.pixels, b2.pixels);

    // Not trivially equal: the scene covers much of the frame with several colours.
    std::size_t background = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
      if (a.pixels[i] == a.pixels[0] && a.pixels[i + 1] == a.pixels[1] &&
          a.pixels[i + 2] == a.pixels[2]) {
        ++background;
      }
    }
    EXPECT_LT(background, a.pixels.size() / 4 * 3 / 4);
  }
}

TEST(GlBackend, ManyEglContextsShareOneDisplay) {
  unsetenv("DISPLAY");
  for (int round = 0; round < 2; ++round) {
    GlContext a(16, 16, GlBackend::egl);
    GlContext b(32, 8, GlBackend::egl);
    a.make_current();
    EXPECT_TRUE(a.is_current());
    b.make_current();
    EXPECT_TRUE(b.is_current());
    EXPECT_FALSE(a.is_current());
    EXPECT_EQ(b.read_pixels().width, 32);
    GlContext moved = std::move(a);
    moved.make_current();
    EXPECT_EQ(moved.read_pixels().height, 16);
  }
}

}  // namespace
}  // namespace fingergait::render
