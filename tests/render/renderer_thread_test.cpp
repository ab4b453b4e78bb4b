// Tests the renderer on a thread of its own (render/renderer_thread.h) through one GL
// context: its warm-up scene, drawn; each of several callers handed its own scene's image
// on every draw, checked against pixels computed by hand; a bad scene failing only its own
// caller's draw; a failed set-up failing every caller at once.
#include "fingergait/render/renderer_thread.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>
#include <vector>

namespace fingergait::render {
namespace {

constexpr int kWidth = 64, kHeight = 48;

RendererOptions options(int width = kWidth, int height = kHeight) {
  RendererOptions o;
  o.width = width;
  o.height = height;
  o.samples = 4;
  return o;
}

// The one renderer thread (one GL context) of these tests, warmed up with its own scene.
class RendererThreadTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    thread_ = std::make_unique<RendererThread>(options(), opaque_warm_up());
  }
  static void TearDownTestSuite() { thread_.reset(); }
  static RendererThread& thread() { return *thread_; }

 private:
  static std::unique_ptr<RendererThread> thread_;
};
std::unique_ptr<RendererThread> RendererThreadTest::thread_;

std::uint8_t byte(float c) { return static_cast<std::uint8_t>(std::lround(255.0f * c)); }

// The world in pixels (x right, y up from the bottom row), background `bg`, and a black
// square [x0, x0 + 8) × [8, 16) in pixels: on pixel boundaries, so every pixel is wholly
// in or out.
Scene marked(const Color& bg, double x0) {
  Scene s;
  s.view = View{0, kWidth, 0, kHeight};
  s.background = bg;
  FilledPolygon sq;
  sq.points = {Vec2(x0, 32), Vec2(x0 + 8, 32), Vec2(x0 + 8, 40), Vec2(x0, 40)};
  sq.fill = Color{0, 0, 0, 1};
  s.items.push_back(sq);
  return s;
}

// Whether `image` is marked(bg, x0) drawn: the square (rows 8 to 15 from the top) black, the
// rest the background's bytes.
bool shows(const ImageRgba8& image, const Color& bg, int x0) {
  if (image.width != kWidth || image.height != kHeight) return false;
  const std::array<std::uint8_t, 4> back{byte(bg.r), byte(bg.g), byte(bg.b), 255};
  const std::array<std::uint8_t, 4> black{0, 0, 0, 255};
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool in = x >= x0 && x < x0 + 8 && y >= 8 && y < 16;
      if (image.at(x, y) != (in ? black : back)) return false;
    }
  return true;
}

// One grey square [0.25, 0.75]² in the unit view, opaque, no outline. On 64 x 48 (48 px a
// unit, the view centred: x0 = 8) it covers columns 20 to 43 and rows 12 to 35 exactly.
TEST_F(RendererThreadTest, TheWarmUpIsOneOpaqueGreySquare) {
  const Scene s = opaque_warm_up();
  EXPECT_EQ(s.view.x_min, 0.0);
  EXPECT_EQ(s.view.x_max, 1.0);
  EXPECT_EQ(s.view.y_min, 0.0);
  EXPECT_EQ(s.view.y_max, 1.0);
  ASSERT_EQ(s.items.size(), 1u);
  const auto* sq = std::get_if<FilledPolygon>(&s.items[0]);
  ASSERT_NE(sq, nullptr);
  EXPECT_EQ(sq->fill.a, 1.0f);
  EXPECT_EQ(sq->fill.r, 0.5f);
  EXPECT_EQ(sq->outline_width, 0.0);
  const ImageRgba8 image = thread().draw(s);
  int grey = 0, white = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const auto p = image.at(x, y);
      const bool in = x >= 20 && x < 44 && y >= 12 && y < 36;
      if (in) {
        grey += std::abs(p[0] - 128) <= 1 && p[0] == p[1] && p[1] == p[2] && p[3] == 255;
      } else {
        white += p == std::array<std::uint8_t, 4>{255, 255, 255, 255};
      }
    }
  }
  EXPECT_EQ(grey, 24 * 24);
  EXPECT_EQ(white, kWidth * kHeight - 24 * 24);
  EXPECT_EQ(thread().width(), kWidth);
  EXPECT_EQ(thread().height(), kHeight);
}

// Four callers, each with its own background and square, draw in turns: every image each
// one gets back, draw after draw, is its own scene's.
TEST_F(RendererThreadTest, EachCallerGetsItsOwnScenesImageEveryTime) {
  constexpr int kCallers = 4, kDraws = 6;
  std::array<int, kCallers> right{};
  std::vector<std::thread> callers;
  for (int k = 0; k < kCallers; ++k) {
    callers.emplace_back([k, &right] {
      const Color bg{0.2f * static_cast<float>(k), 1.0f - 0.2f * static_cast<float>(k), 0.6f, 1};
      const Scene scene = marked(bg, 4 + 12 * k);
      ImageRgba8 reused;
      for (int d = 0; d < kDraws; ++d) {
        if (d % 2 == 0) {
          right[static_cast<std::size_t>(k)] += shows(thread().draw(scene), bg, 4 + 12 * k);
        } else {
          thread().draw(scene, reused);
          right[static_cast<std::size_t>(k)] += shows(reused, bg, 4 + 12 * k);
        }
      }
    });
  }
  for (std::thread& t : callers) t.join();
  for (int k = 0; k < kCallers; ++k) EXPECT_EQ(right[static_cast<std::size_t>(k)], kDraws) << k;
  // And one caller alternating two scenes gets each one's image in its turn.
  const Color red{1, 0, 0, 1}, blue{0, 0, 1, 1};
  for (int d = 0; d < 4; ++d) {
    EXPECT_TRUE(shows(thread().draw(marked(red, 2)), red, 2)) << d;
    EXPECT_TRUE(shows(thread().draw(marked(blue, 50)), blue, 50)) << d;
  }
}

// A caller whose scene is bad gets the error, every time; the others drawing meanwhile get
// their images.
TEST_F(RendererThreadTest, ABadSceneFailsOnlyItsOwnCaller) {
  Scene bad = marked(Color{1, 1, 1, 1}, 10);
  std::get<FilledPolygon>(bad.items[0]).points[1].x() = NAN;
  int errors = 0, wrong_errors = 0, good = 0;
  std::thread failing([&] {
    for (int d = 0; d < 5; ++d) {
      try {
        thread().draw(bad);
        ++wrong_errors;
      } catch (const std::invalid_argument& e) {
        errors += std::string(e.what()).find("item 0 (FilledPolygon)") != std::string::npos;
      } catch (...) {
        ++wrong_errors;
      }
    }
  });
  const Color green{0, 1, 0, 1};
  for (int d = 0; d < 5; ++d) good += shows(thread().draw(marked(green, 30)), green, 30);
  failing.join();
  EXPECT_EQ(errors, 5);
  EXPECT_EQ(wrong_errors, 0);
  EXPECT_EQ(good, 5);
}

// A renderer that could not be made (a width of 0: refused before any context) fails every
// draw of every caller with the constructor's error, callers at once included, and still
// reports its options' size.
TEST(RendererThread, AFailedSetUpFailsEveryCaller) {
  RendererThread broken(options(0, kHeight));
  EXPECT_EQ(broken.width(), 0);
  EXPECT_EQ(broken.height(), kHeight);
  const Scene scene = marked(Color{1, 1, 1, 1}, 0);
  std::array<int, 3> failed{};
  std::vector<std::thread> callers;
  for (std::size_t k = 0; k < failed.size(); ++k) {
    callers.emplace_back([&, k] {
      for (int d = 0; d < 3; ++d) {
        try {
          broken.draw(scene);
        } catch (const std::invalid_argument& e) {
          failed[k] += std::string(e.what()).find("size 0x48") != std::string::npos;
        }
      }
    });
  }
  for (std::thread& t : callers) t.join();
  for (const int f : failed) EXPECT_EQ(f, 3);
}

}  // namespace
}  // namespace fingergait::render
