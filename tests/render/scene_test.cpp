// Tests the view's pixel map (render/scene.h: pixel_map) where renderer_test's PixelMap test
// does not reach: the edges of the limiting direction on the image's edges in both
// directions, and the refusals of a scale that is not finite or not positive.
#include "fingergait/render/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace fingergait::render {
namespace {

// A 4 x 1 view on 200 x 100: 50 px a unit, limited by the width; x from 0 to 200, the view's
// y band [−0.5, 0.5] on rows 75 to 25 and the image's top and bottom rows at y ±1.
TEST(PixelMap, EdgesOfTheLimitingDirectionOnTheImagesEdges) {
  const PixelMap wide = pixel_map(View{-2, 2, -0.5, 0.5}, 200, 100);
  EXPECT_DOUBLE_EQ(wide.scale, 50.0);
  EXPECT_DOUBLE_EQ(wide.to_pixel(Vec2(-2, 0)).x(), 0.0);
  EXPECT_DOUBLE_EQ(wide.to_pixel(Vec2(2, 0)).x(), 200.0);
  EXPECT_DOUBLE_EQ(wide.to_pixel(Vec2(0, 0.5)).y(), 25.0);
  EXPECT_DOUBLE_EQ(wide.to_pixel(Vec2(0, -0.5)).y(), 75.0);
  EXPECT_DOUBLE_EQ(wide.to_world(Vec2(100, 0)).y(), 1.0);
  EXPECT_DOUBLE_EQ(wide.to_world(Vec2(100, 100)).y(), -1.0);
  // The centre of pixel (0, 0) is the world point half a pixel in from the top-left corner.
  const PixelMap unit = pixel_map(View{0, 10, 0, 5}, 10, 5);
  EXPECT_DOUBLE_EQ(unit.to_world(Vec2(0.5, 0.5)).x(), 0.5);
  EXPECT_DOUBLE_EQ(unit.to_world(Vec2(0.5, 0.5)).y(), 4.5);
}

TEST(PixelMap, RefusesSizesAndScalesItCannotUse) {
  EXPECT_THROW(pixel_map(View{}, 10, 0), std::invalid_argument);
  EXPECT_THROW(pixel_map(View{}, -1, 10), std::invalid_argument);
  EXPECT_THROW(pixel_map(View{-INFINITY, 1, 0, 1}, 10, 10), std::invalid_argument);
  EXPECT_THROW(pixel_map(View{0, 1, 0, INFINITY}, 10, 10), std::invalid_argument);
  // Spans of 2e308 overflow to infinity: a scale of 0.
  EXPECT_THROW(pixel_map(View{-1e308, 1e308, -1e308, 1e308}, 10, 10), std::invalid_argument);
  // Spans of a denormal: both scales overflow.
  EXPECT_THROW(pixel_map(View{0, 1e-320, 0, 1e-320}, 10, 10), std::invalid_argument);
  // One overflowing direction alone is not the limiting one: the other sets the scale.
  EXPECT_DOUBLE_EQ(pixel_map(View{0, 1e-320, 0, 2}, 10, 10).scale, 5.0);
}

}  // namespace
}  // namespace fingergait::render
