// Tests the offscreen renderer: colours, areas, antialiasing, strokes, labels, views, bytes.
#include "fingergait/render/renderer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "fingergait/render/png_writer.h"
#include "fingergait/render/renderer_thread.h"
#include "fingergait/render/scene.h"

namespace fingergait::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A view in which world units are pixels: world (x, y) is pixel (x, height - y).
View pixel_view(int width, int height) {
  return View{0.0, static_cast<double>(width), 0.0, static_cast<double>(height)};
}

RendererOptions options(int width, int height, int samples = 4) {
  RendererOptions o;
  o.width = width;
  o.height = height;
  o.samples = samples;
  return o;
}

// Sum over the image of how far the red channel went from white towards black (0..1 per
// pixel): the area, in pixels, that black shapes on white cover.
double black_coverage(const ImageRgba8& image) {
  double sum = 0.0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) sum += (255 - image.pixels[i]) / 255.0;
  return sum;
}

FilledPolygon rectangle(double x0, double y0, double x1, double y1, Color fill) {
  FilledPolygon p;
  p.points = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
  p.fill = fill;
  return p;
}

void expect_rgba(const std::array<std::uint8_t, 4>& got, int r, int g, int b, int a, int tol,
                 const std::string& where) {
  EXPECT_NEAR(got[0], r, tol) << where;
  EXPECT_NEAR(got[1], g, tol) << where;
  EXPECT_NEAR(got[2], b, tol) << where;
  EXPECT_NEAR(got[3], a, tol) << where;
}

// A frame like the paper's Fig. 8: an ellipse with an orientation mark, three two-link
// fingers with joints and tips, contacts with friction sectors, a label; about 30 items.
Scene fig8_like_scene(double t) {
  Scene scene;
  scene.view = View{-2.0, 2.0, -1.5, 1.5};
  const double theta = 0.8 * t;
  FilledPolygon object;
  for (int k = 0; k < 200; ++k) {
    const double s = 2.0 * kPi * k / 200;
    const Vec2 p(0.9 * std::cos(s), 0.5 * std::sin(s));
    object.points.push_back(Vec2(std::cos(theta) * p.x() - std::sin(theta) * p.y() + 0.1 * t,
                                 std::sin(theta) * p.x() + std::cos(theta) * p.y()));
  }
  object.fill = Color{0.75f, 0.8f, 0.9f, 1.0f};
  object.outline = Color{0.1f, 0.1f, 0.2f, 1.0f};
  object.outline_width = 2.0;
  scene.items.push_back(object);
  scene.items.push_back(
      Polyline{{Vec2(0.1 * t, 0.0), Vec2(0.1 * t + 0.6 * std::cos(theta), 0.6 * std::sin(theta))},
               Color{0.8f, 0.1f, 0.1f, 1.0f},
               3.0,
               false});
  for (int f = 0; f < 3; ++f) {
    const double a = 2.0 * kPi * f / 3.0 + 0.2 * t;
    const Vec2 base(1.6 * std::cos(a), 1.3 * std::sin(a));
    const Vec2 knee = base * 0.8 + Vec2(0.2 * std::sin(a + t), 0.2 * std::cos(a));
    const Vec2 tip = base * 0.45;
    scene.items.push_back(Polyline{{base, knee, tip}, Color{0.3f, 0.3f, 0.3f, 1.0f}, 8.0, false});
    scene.items.push_back(Disk{base, 0.05, Color{0.2f, 0.2f, 0.2f, 1.0f}, {}, 0.0});
    scene.items.push_back(Disk{knee, 0.04, Color{1, 1, 1, 1}, Color{0, 0, 0, 1}, 1.5});
    scene.items.push_back(Disk{tip, 0.08, Color{0.9f, 0.6f, 0.2f, 1.0f}, Color{0, 0, 0, 1}, 1.5});
    FilledPolygon sector;
    sector.points = {tip, tip + 0.4 * Vec2(std::cos(a + kPi - 0.3), std::sin(a + kPi - 0.3)),
                     tip + 0.4 * Vec2(std::cos(a + kPi + 0.3), std::sin(a + kPi + 0.3))};
    sector.fill = Color{0.2f, 0.7f, 0.2f, 0.35f};
    sector.outline = Color{0.1f, 0.5f, 0.1f, 0.8f};
    sector.outline_width = 1.0;
    scene.items.push_back(sector);
    scene.items.push_back(Disk{tip * 0.9, 0.02, Color{0, 0, 0, 1}, {}, 0.0});
    scene.items.push_back(Polyline{{tip, tip * 0.6}, Color{0.1f, 0.3f, 0.9f, 0.7f}, 2.0, false});
  }
  char text[96];
  std::snprintf(text, sizeof text, "frame %d   t = %.2f s   roll 2   FC: yes   θ = %.0f°",
                static_cast<int>(t * 10), t, theta * 180.0 / kPi);
  scene.items.push_back(Label{12.0, 30.0, text, 20.0, Color{0, 0, 0, 1}});
  return scene;
}

TEST(Renderer, DrawsWithoutADisplay) {
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  Renderer renderer(options(64, 48));
  EXPECT_EQ(renderer.width(), 64);
  EXPECT_EQ(renderer.height(), 48);
  const ImageRgba8 image = renderer.draw(Scene{});
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 48);
  ASSERT_EQ(image.pixels.size(), 4u * 64 * 48);
  expect_rgba(image.at(10, 10), 255, 255, 255, 255, 0, "white background");
}

TEST(Renderer, FilledSquareHasItsColourInsideAndBackgroundOutside) {
  Renderer renderer(options(100, 100));
  Scene scene;
  scene.view = pixel_view(100, 100);
  scene.background = Color{0.1f, 0.2f, 0.3f, 1.0f};
  // Pixels x in [20, 60], rows y in [100 - 60, 100 - 20] = [40, 80].
  scene.items.push_back(rectangle(20, 20, 60, 60, Color{0.2f, 0.6f, 0.8f, 1.0f}));
  const ImageRgba8 image = renderer.draw(scene);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      const bool inside = x >= 20 && x < 60 && y >= 40 && y < 80;
      const bool outside = x < 19 || x > 60 || y < 39 || y > 80;
      const std::string where = "pixel " + std::to_string(x) + "," + std::to_string(y);
      if (inside) expect_rgba(image.at(x, y), 51, 153, 204, 255, 0, where);
      if (outside) expect_rgba(image.at(x, y), 26, 51, 77, 255, 1, where);
    }
  }
  // The background is the same where tiles were resolved (0, 0) and where not (99, 99).
  EXPECT_EQ(image.at(0, 0), image.at(99, 99));
  EXPECT_EQ(image.at(70, 10), image.at(99, 99));
}

TEST(Renderer, DiskAreaIsPiRSquared) {
  for (const int samples : {1, 4}) {
    Renderer renderer(options(200, 200, samples));
    for (const double r : {12.5, 37.3, 80.0}) {
      Scene scene;
      scene.view = pixel_view(200, 200);
      scene.items.push_back(Disk{Vec2(100.3, 99.6), r, Color{0, 0, 0, 1}, {}, 0.0});
      const double area = black_coverage(renderer.draw(scene));
      EXPECT_NEAR(area / (kPi * r * r), 1.0, 0.01) << "r = " << r << ", samples = " << samples;
    }
  }
}

TEST(Renderer, DiskOutlineCoversAnAnnulus) {
  Renderer renderer(options(200, 200));
  Scene scene;
  scene.view = pixel_view(200, 200);
  scene.items.push_back(Disk{Vec2(100, 100), 50.0, Color{0, 0, 0, 0}, Color{0, 0, 0, 1}, 4.0});
  const double area = black_coverage(renderer.draw(scene));
  EXPECT_NEAR(area / (2.0 * kPi * 50.0 * 4.0), 1.0, 0.02);
}

TEST(PixelMap, RoundTripAndAspect) {
  // A square view in a square image: one world unit is 50 pixels, y flips.
  const PixelMap square = pixel_map(View{-1, 1, -1, 1}, 100, 100);
  EXPECT_DOUBLE_EQ(square.scale, 50.0);
  EXPECT_DOUBLE_EQ(square.x0, 50.0);
  EXPECT_DOUBLE_EQ(square.y0, 50.0);
  EXPECT_TRUE(square.to_pixel(Vec2(1, 1)).isApprox(Vec2(100, 0)));

  // A 2:1 view in a square image: widened vertically, centred.
  const PixelMap wide = pixel_map(View{0, 4, 0, 2}, 100, 100);
  EXPECT_DOUBLE_EQ(wide.scale, 25.0);
  EXPECT_TRUE(wide.to_pixel(Vec2(0, 0)).isApprox(Vec2(0, 75)));
  EXPECT_TRUE(wide.to_pixel(Vec2(4, 2)).isApprox(Vec2(100, 25)));
  EXPECT_TRUE(wide.to_pixel(Vec2(2, 1)).isApprox(Vec2(50, 50)));

  // A tall view in a wide image: widened horizontally.
  const PixelMap tall = pixel_map(View{0, 1, -3, 0}, 300, 100);
  EXPECT_NEAR(tall.scale, 100.0 / 3.0, 1e-12);
  EXPECT_NEAR(tall.to_pixel(Vec2(0.5, -1.5)).x(), 150.0, 1e-12);
  EXPECT_NEAR(tall.to_pixel(Vec2(0.5, -1.5)).y(), 50.0, 1e-12);
  EXPECT_NEAR(tall.to_pixel(Vec2(0.5, 0.0)).y(), 0.0, 1e-12);

  // Round trips.
  for (const PixelMap& m : {square, wide, tall}) {
    for (const Vec2& p : {Vec2(0.3, -0.7), Vec2(12.5, 3.25), Vec2(-1e3, 1e-3)}) {
      EXPECT_LT((m.to_world(m.to_pixel(p)) - p).norm(), 1e-9 * (1.0 + p.norm()));
    }
  }

  // Bad views and sizes.
  EXPECT_THROW(pixel_map(View{1, 1, 0, 1}, 10, 10), std::invalid_argument);
  EXPECT_THROW(pixel_map(View{0, 1, 2, 1}, 10, 10), std::invalid_argument);
  EXPECT_THROW(pixel_map(View{0, NAN, 0, 1}, 10, 10), std::invalid_argument);
  EXPECT_THROW(pixel_map(View{0, 1, 0, 1}, 0, 10), std::invalid_argument);
}

TEST(Renderer, NonSquareViewIsCentredInASquareImage) {
  Renderer renderer(options(100, 100));
  Scene scene;
  scene.view = View{0, 4, 0, 2};
  scene.background = Color{1, 1, 1, 1};
  scene.items.push_back(rectangle(0, 0, 4, 2, Color{0, 0, 0, 1}));
  const ImageRgba8 image = renderer.draw(scene);
  // Rows 25..74 are the view; above and below is background; all columns are covered.
  for (int x = 0; x < 100; x += 7) {
    EXPECT_EQ(image.at(x, 24)[0], 255) << x;
    EXPECT_EQ(image.at(x, 25)[0], 0) << x;
    EXPECT_EQ(image.at(x, 74)[0], 0) << x;
    EXPECT_EQ(image.at(x, 75)[0], 255) << x;
  }
  EXPECT_EQ(image.at(0, 50)[0], 0);
  EXPECT_EQ(image.at(99, 50)[0], 0);
  EXPECT_NEAR(black_coverage(image), 100.0 * 50.0, 1.0);
}

TEST(Renderer, MultisamplingAntialiasesEdges) {
  // A slanted triangle, black on white; count pixels strictly between the two.
  Scene scene;
  scene.view = pixel_view(120, 120);
  FilledPolygon tri;
  tri.points = {Vec2(10.2, 12.7), Vec2(108.9, 31.3), Vec2(47.1, 105.6)};
  tri.fill = Color{0, 0, 0, 1};
  scene.items.push_back(tri);
  const auto intermediate = [](const ImageRgba8& image) {
    int n = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
      n += image.pixels[i] > 0 && image.pixels[i] < 255;
    }
    return n;
  };
  Renderer aa(options(120, 120, 4));
  Renderer aliased(options(120, 120, 1));
  const ImageRgba8 smooth = aa.draw(scene);
  const ImageRgba8 jagged = aliased.draw(scene);
  EXPECT_GT(intermediate(smooth), 150);  // the perimeter is about 280 pixels
  EXPECT_EQ(intermediate(jagged), 0);
  // Same area either way.
  EXPECT_NEAR(black_coverage(smooth), black_coverage(jagged), 0.01 * black_coverage(jagged));
}

TEST(Renderer, PolylineCoversLengthTimesWidth) {
  Renderer renderer(options(160, 160));
  // A slanted straight stroke: butt ends, area L w.
  {
    Scene scene;
    scene.view = pixel_view(160, 160);
    const Vec2 a(20.3, 30.1), b(140.7, 111.9);
    scene.items.push_back(Polyline{{a, b}, Color{0, 0, 0, 1}, 3.5, false});
    EXPECT_NEAR(black_coverage(renderer.draw(scene)) / ((b - a).norm() * 3.5), 1.0, 0.01);
  }
  // A right-angle corner of width w: 2 L w, less the inner square (w/2)² counted twice,
  // plus the round join's outer quarter disk π (w/2)² / 4.
  {
    Scene scene;
    scene.view = pixel_view(160, 160);
    const double w = 6.0;
    scene.items.push_back(
        Polyline{{Vec2(20, 20), Vec2(120, 20), Vec2(120, 120)}, Color{0, 0, 0, 1}, w, false});
    const double expected = 2 * 100 * w - w * w / 4 + kPi * w * w / 16;
    EXPECT_NEAR(black_coverage(renderer.draw(scene)) / expected, 1.0, 0.01);
  }
}

TEST(Renderer, TranslucentStrokeBlendsOncePerPixel) {
  // A closed square stroke at alpha 0.5: its corners and crossings are no darker than its sides.
  Renderer renderer(options(100, 100));
  Scene scene;
  scene.view = pixel_view(100, 100);
  scene.items.push_back(Polyline{
      {Vec2(20, 20), Vec2(80, 20), Vec2(80, 80), Vec2(20, 80)}, Color{0, 0, 0, 0.5f}, 8.0, true});
  scene.items.push_back(Polyline{
      {Vec2(30, 30), Vec2(70, 70), Vec2(70, 30), Vec2(30, 70)}, Color{0, 0, 0, 0.5f}, 6.0, false});
  const ImageRgba8 image = renderer.draw(scene);
  const int side = image.at(50, 80)[0];  // world (50, 20)
  EXPECT_NEAR(side, 128, 1);
  EXPECT_EQ(image.at(80, 80)[0], side);  // corner (80, 20)
  EXPECT_EQ(image.at(20, 20)[0], side);  // corner (20, 80)
  EXPECT_EQ(image.at(50, 50)[0], side);  // the open polyline's self-crossing
  EXPECT_EQ(image.at(70, 30)[0], side);  // its joint (70, 70)
}

TEST(Renderer, LabelDrawsInsideItsBox) {
  Renderer renderer(options(400, 80));
  Scene scene;
  scene.view = pixel_view(400, 80);
  const double x = 10.0, y = 50.0, size = 24.0;
  const std::string text = "Hello, fingergait";
  scene.items.push_back(Label{x, y, text, size, Color{0, 0, 0, 1}});
  const ImageRgba8 image = renderer.draw(scene);
  int dark = 0, stray = 0, min_x = 1 << 20, max_x = -1, min_y = 1 << 20, max_y = -1;
  for (int py = 0; py < image.height; ++py) {
    for (int px = 0; px < image.width; ++px) {
      const auto p = image.at(px, py);
      EXPECT_EQ(p[3], 255);
      if (p[0] == 255) continue;
      // Any ink: within the line box, from one em above the baseline to 0.3 em below.
      const bool in_box = px >= x - 2 && px <= x + 0.75 * size * text.size() && py >= y - size &&
                          py <= y + 0.3 * size;
      stray += !in_box;
      if (p[0] < 128) {
        ++dark;
        min_x = std::min(min_x, px);
        max_x = std::max(max_x, px);
        min_y = std::min(min_y, py);
        max_y = std::max(max_y, py);
      }
    }
  }
  EXPECT_EQ(stray, 0);
  EXPECT_GT(dark, 200);
  EXPECT_NEAR(min_x, x + 2, 3);              // H's left side bearing
  EXPECT_NEAR(min_y, y - 0.73 * size, 2.5);  // cap height of DejaVu Sans
  EXPECT_GE(max_y, y + 2);                   // the descenders of g
  const double advance = renderer.label_width(text, size);
  EXPECT_GT(advance, 0.4 * size * text.size());
  EXPECT_GE(max_x, x + advance - 0.15 * size);  // the last glyph's right side bearing
  EXPECT_LE(max_x, x + advance + 2);

  // Non-ASCII text, labels that leave the image and an empty label draw without error.
  scene.items = {Label{-5.0, 20.0, "θ = 120°, μ", 16.0, Color{1, 0, 0, 1}},
                 Label{390.0, 90.0, "off the edge", 30.0, Color{0, 0, 0, 1}},
                 Label{10.0, 10.0, "", 10.0, Color{0, 0, 0, 1}},
                 Label{10.0, 60.0, "bad \xff\xfe utf-8 \xe2\x82", 12.0, Color{0, 0, 0, 1}}};
  EXPECT_NO_THROW(renderer.draw(scene));
}

TEST(Renderer, SameSceneGivesIdenticalBytes) {
  const Scene scene = fig8_like_scene(1.3);
  Renderer a(options(320, 240));
  Renderer b(options(320, 240));
  const ImageRgba8 first = a.draw(scene);
  const ImageRgba8 other = b.draw(scene);
  const ImageRgba8 again = a.draw(scene);
  EXPECT_TRUE(first.pixels == again.pixels);
  EXPECT_TRUE(first.pixels == other.pixels);
  // A moved renderer keeps drawing the same.
  Renderer moved = std::move(a);
  EXPECT_TRUE(moved.draw(scene).pixels == first.pixels);
}

// draw(scene, image) reuses the buffer: whatever it held (another scene, another size, a
// transparent background), the result is a fresh draw's bytes. A renderer that drew only
// opaque shapes before its first translucent stroke (its depth buffer made then) draws it
// as one that drew the stroke first.
TEST(Renderer, DrawIntoAReusedImageGivesAFreshDrawsBytes) {
  const Scene scene = fig8_like_scene(1.3);
  Renderer fresh(options(320, 240));
  const ImageRgba8 expected = fresh.draw(scene);

  Renderer r(options(320, 240));
  Scene opaque;
  opaque.view = pixel_view(320, 240);
  opaque.background = Color{0.2f, 0.3f, 0.4f, 1};
  opaque.items.push_back(rectangle(10, 10, 300, 200, Color{1, 0, 0, 1}));
  ImageRgba8 image{7, 3, std::vector<std::uint8_t>(84, 9)};
  r.draw(opaque, image);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 240);
  EXPECT_TRUE(image.pixels == r.draw(opaque).pixels);
  r.draw(scene, image);
  EXPECT_TRUE(image.pixels == expected.pixels);
  Scene clear;
  clear.view = pixel_view(320, 240);
  clear.background = Color{0, 0, 0, 0};
  r.draw(clear, image);
  expect_rgba(image.at(5, 5), 0, 0, 0, 0, 0, "transparent background over a reused image");
  r.draw(scene, image);
  EXPECT_TRUE(image.pixels == expected.pixels);
}

// A RendererThread draws a plain Renderer's bytes, scene after scene, warmed up or not; a
// set-up that fails (a bad size) fails every draw with the constructor's exception; one
// destroyed without drawing joins its thread.
TEST(RendererThread, DrawsAPlainRenderersBytes) {
  const Scene a = fig8_like_scene(0.4), b = fig8_like_scene(2.1);
  Renderer plain(options(320, 240));
  const ImageRgba8 pa = plain.draw(a), pb = plain.draw(b);
  RendererThread cold(options(320, 240));
  RendererThread warm(options(320, 240), b);
  EXPECT_TRUE(cold.draw(a).pixels == pa.pixels);
  EXPECT_TRUE(cold.draw(b).pixels == pb.pixels);
  EXPECT_TRUE(warm.draw(a).pixels == pa.pixels);

  RendererThread bad(options(0, 10));
  EXPECT_THROW(bad.draw(a), std::invalid_argument);
  EXPECT_THROW(bad.draw(a), std::invalid_argument);
  Scene broken = a;
  broken.background = Color{NAN, 0, 0, 1};
  EXPECT_THROW(cold.draw(broken), std::invalid_argument);
  EXPECT_TRUE(cold.draw(a).pixels == pa.pixels);  // still drawing after an error
  { RendererThread unused(options(64, 64)); }

  // Callers on two threads take turns; draw into a reused image.
  ImageRgba8 ia, ib;
  std::thread other([&] {
    for (int k = 0; k < 5; ++k) warm.draw(b, ib);
  });
  for (int k = 0; k < 5; ++k) warm.draw(a, ia);
  other.join();
  EXPECT_TRUE(ia.pixels == pa.pixels);
  EXPECT_TRUE(ib.pixels == pb.pixels);
  EXPECT_EQ(warm.width(), 320);
  EXPECT_EQ(warm.height(), 240);
}

TEST(Renderer, UntunedTranslucentSceneComposites) {
  // Four translucent shapes that overlap, a star-shaped polygon and a four-finger layout.
  Renderer renderer(options(300, 300));
  Scene scene;
  scene.view = View{-1.5, 1.5, -1.5, 1.5};
  scene.background = Color{1, 1, 1, 1};
  scene.items.push_back(Disk{Vec2(-0.3, 0.0), 0.8, Color{1, 0, 0, 0.5f}, {}, 0.0});
  scene.items.push_back(rectangle(-0.6, -0.6, 0.9, 0.6, Color{0, 0, 1, 0.5f}));
  FilledPolygon star;  // star-shaped about its first vertex, the centre
  star.points.push_back(Vec2(0.4, 0.4));
  for (int k = 0; k <= 10; ++k) {
    const double s = 2.0 * kPi * k / 10, r = k % 2 == 0 ? 0.9 : 0.4;
    star.points.push_back(Vec2(0.4 + r * std::cos(s), 0.4 + r * std::sin(s)));
  }
  star.fill = Color{0, 0.8f, 0, 0.3f};
  star.outline = Color{0, 0.3f, 0, 0.6f};
  star.outline_width = 3.0;
  scene.items.push_back(star);
  for (int f = 0; f < 4; ++f) {
    const double a = kPi / 2 * f + 0.3;
    const Vec2 base(1.4 * std::cos(a), 1.4 * std::sin(a));
    scene.items.push_back(Polyline{{base, base * 0.7 + Vec2(0.2, -0.1), base * 0.35},
                                   Color{0.2f, 0.2f, 0.2f, 0.6f},
                                   10.0,
                                   false});
    scene.items.push_back(
        Disk{base * 0.35, 0.07, Color{1, 0.5f, 0, 0.7f}, Color{0, 0, 0, 0.5f}, 2});
  }
  scene.items.push_back(Label{5, 295, "four fingers", 14, Color{0, 0, 0, 0.8f}});
  ImageRgba8 image;
  ASSERT_NO_THROW(image = renderer.draw(scene));

  // Where red (0.5) then blue (0.5) overlap alone: ((1 + 0)/2 ... ) = (0.5, 0.25, 0.75).
  const PixelMap map = pixel_map(scene.view, 300, 300);
  const Vec2 both = map.to_pixel(Vec2(-0.4, -0.3));
  expect_rgba(image.at(static_cast<int>(both.x()), static_cast<int>(both.y())), 128, 64, 191, 255,
              2, "red under blue");
  const Vec2 red = map.to_pixel(Vec2(-0.9, 0.0));
  expect_rgba(image.at(static_cast<int>(red.x()), static_cast<int>(red.y())), 255, 128, 128, 255, 2,
              "red alone");
}

TEST(Renderer, TranslucentStrokesBlendAcrossDepthLayerResets) {
  // Each translucent stroke takes a depth layer, carried over from frame to frame, and the
  // depth buffer is cleared when the 2^19 layers run out (renderer.cpp). Empty translucent
  // polylines take layers and draw nothing: after 15 frames of 2^15 and 2^15 - 1 more, the
  // red stroke takes the last layer and the blue one comes after the reset.
  Renderer renderer(options(20, 20));
  Scene filler;
  filler.view = pixel_view(20, 20);
  filler.items.assign(1 << 15, Polyline{{}, Color{0, 0, 0, 0.5f}, 1.0, false});
  for (int frame = 0; frame < 15; ++frame) renderer.draw(filler);
  Scene scene = filler;
  scene.items.pop_back();
  scene.items.push_back(Polyline{{Vec2(2, 10), Vec2(18, 10)}, Color{1, 0, 0, 0.5f}, 6.0, false});
  scene.items.push_back(Polyline{{Vec2(10, 2), Vec2(10, 18)}, Color{0, 0, 1, 0.5f}, 6.0, false});
  const ImageRgba8 image = renderer.draw(scene);
  // Blue (0.5) over red (0.5) over white: (0.5, 0.25, 0.75).
  expect_rgba(image.at(10, 10), 128, 64, 191, 255, 2, "blue over red");
  expect_rgba(image.at(4, 10), 255, 128, 128, 255, 2, "red");
  // Where the layers start makes no difference.
  EXPECT_TRUE(renderer.draw(scene).pixels == image.pixels);
  Renderer fresh(options(20, 20));
  EXPECT_TRUE(fresh.draw(scene).pixels == image.pixels);
}

TEST(Renderer, TransparentBackgroundGivesStraightAlpha) {
  Renderer renderer(options(50, 50));
  Scene scene;
  scene.view = pixel_view(50, 50);
  scene.background = Color{0, 0, 0, 0};
  scene.items.push_back(rectangle(10, 10, 40, 40, Color{1, 0.5f, 0, 0.5f}));
  const ImageRgba8 image = renderer.draw(scene);
  expect_rgba(image.at(25, 25), 255, 128, 0, 128, 1, "half-transparent orange");
  expect_rgba(image.at(2, 2), 0, 0, 0, 0, 0, "transparent background");
}

TEST(Renderer, RejectsBadInput) {
  EXPECT_THROW(Renderer(options(0, 10)), std::invalid_argument);
  EXPECT_THROW(Renderer(options(10, 10, 0)), std::invalid_argument);
  EXPECT_THROW(Renderer(options(10, 10, 1000)), std::invalid_argument);
  RendererOptions no_font = options(10, 10);
  no_font.font_path = "/nonexistent/NoSuchFont.ttf";
  try {
    Renderer r(no_font);
    ADD_FAILURE() << "a missing font was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("NoSuchFont.ttf"), std::string::npos) << e.what();
  }

  Renderer renderer(options(20, 20));
  Scene scene;
  scene.items.push_back(Polyline{{Vec2(0, 0), Vec2(NAN, 1)}, Color{}, 1.0, false});
  EXPECT_THROW(renderer.draw(scene), std::invalid_argument);
  scene.items = {Disk{Vec2(0, 0), -1.0, Color{}, {}, 0.0}};
  EXPECT_THROW(renderer.draw(scene), std::invalid_argument);
  scene.items = {Polyline{{Vec2(0, 0), Vec2(1, 1)}, Color{}, -2.0, false}};
  EXPECT_THROW(renderer.draw(scene), std::invalid_argument);
  scene.items = {Label{0, 0, "x", 0.0, Color{}}};
  EXPECT_THROW(renderer.draw(scene), std::invalid_argument);
  scene.items = {rectangle(0, 0, 1, 1, Color{NAN, 0, 0, 1})};
  EXPECT_THROW(renderer.draw(scene), std::invalid_argument);
  // Degenerate but valid items draw nothing.
  scene.items = {FilledPolygon{{Vec2(0, 0), Vec2(1, 1)}, Color{}, {}, 0.0},
                 Polyline{{Vec2(0.5, 0.5), Vec2(0.5, 0.5)}, Color{}, 2.0, false},
                 Disk{Vec2(0, 0), 0.0, Color{}, {}, 0.0}};
  const ImageRgba8 image = renderer.draw(scene);
  EXPECT_EQ(black_coverage(image), 0.0);
}

// Not a timed test: prints the drawing time of a 40-frame export at 960x720 (no PNG).
// With FINGERGAIT_RENDERER_PNG=path it also writes the last frame there, to look at.
TEST(Renderer, FortyFramesAt960x720) {
  Renderer renderer(options(960, 720));
  std::vector<Scene> scenes;
  for (int i = 0; i < 40; ++i) scenes.push_back(fig8_like_scene(0.1 * i));
  std::size_t items = 0;
  for (const Scene& s : scenes) items += s.items.size();
  renderer.draw(scenes[0]);  // warm up
  // The best of three runs, in wall and in CPU time (all threads, llvmpipe's included).
  ImageRgba8 last;
  double best_ms = 1e300, best_cpu_ms = 1e300;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    for (const Scene& s : scenes) last = renderer.draw(s);
    best_cpu_ms =
        std::min(best_cpu_ms, 1e3 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
    best_ms = std::min(
        best_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::printf(
      "40 frames of 960x720, %.1f items each, best of 3: %.1f ms wall (%.2f per frame), "
      "%.1f ms CPU (%.2f per frame)\n",
      static_cast<double>(items) / 40.0, best_ms, best_ms / 40.0, best_cpu_ms, best_cpu_ms / 40.0);
  if (const char* path = std::getenv("FINGERGAIT_RENDERER_PNG")) write_png(path, last);
  EXPECT_EQ(last.width, 960);
}

}  // namespace
}  // namespace fingergait::render
