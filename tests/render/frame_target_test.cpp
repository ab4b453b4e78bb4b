// Tests the read-back's return to straight alpha (render/src/frame_target.h:
// to_straight_alpha) on the CPU, every premultiplied byte pair against C = round(255 C' / A).
// The framebuffers themselves need a GL context: renderer_test draws through them.
#include "frame_target.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fingergait::render::internal {
namespace {

// Every (C', A) with A from 1 to 254, C' in each of the three channels: round half up of
// 255 C' / A, at most 255; alpha itself untouched.
TEST(ToStraightAlpha, EveryPremultipliedPairRoundsToNearest) {
  ImageRgba8 im{256, 254, {}};
  for (int a = 1; a <= 254; ++a)
    for (int c = 0; c < 256; ++c)
      im.pixels.insert(im.pixels.end(),
                       {static_cast<std::uint8_t>(c), static_cast<std::uint8_t>(255 - c),
                        static_cast<std::uint8_t>(c / 2), static_cast<std::uint8_t>(a)});
  to_straight_alpha(im);
  const auto straight = [](int c, int a) {
    return static_cast<int>(std::min(255.0, std::floor(255.0 * c / a + 0.5)));
  };
  int wrong = 0;
  for (int a = 1; a <= 254; ++a) {
    for (int c = 0; c < 256; ++c) {
      const auto p = im.at(c, a - 1);
      wrong += p[0] != straight(c, a) || p[1] != straight(255 - c, a) ||
               p[2] != straight(c / 2, a) || p[3] != a;
      if (wrong == 1 && (p[0] != straight(c, a) || p[3] != a))
        ADD_FAILURE() << "C' = " << c << ", A = " << a << ": " << int(p[0]);
    }
  }
  EXPECT_EQ(wrong, 0);
  // Hand values: 64 / 128 is exactly a half, 128; 32 / 128 is 63.75, 64; 1 / 3 is 85.
  ImageRgba8 few{3, 1, {64, 32, 0, 128, 1, 2, 3, 3, 200, 10, 0, 100}};
  to_straight_alpha(few);
  EXPECT_EQ(few.at(0, 0), (std::array<std::uint8_t, 4>{128, 64, 0, 128}));
  EXPECT_EQ(few.at(1, 0), (std::array<std::uint8_t, 4>{85, 170, 255, 3}));
  EXPECT_EQ(few.at(2, 0), (std::array<std::uint8_t, 4>{255, 26, 0, 100}));  // 510 clamped
}

// Transparent and opaque pixels are left as they are, whatever their colour.
TEST(ToStraightAlpha, TransparentAndOpaquePixelsUnchanged) {
  ImageRgba8 im{4, 1, {7, 8, 9, 0, 250, 1, 2, 0, 7, 8, 9, 255, 0, 128, 255, 255}};
  const ImageRgba8 before = im;
  to_straight_alpha(im);
  EXPECT_TRUE(im.pixels == before.pixels);
  ImageRgba8 empty;
  to_straight_alpha(empty);
  EXPECT_TRUE(empty.pixels.empty());
}

}  // namespace
}  // namespace fingergait::render::internal
