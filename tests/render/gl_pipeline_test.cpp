// Tests the resolve's quads (render/src/gl_pipeline.h: append_resolve_quads) on the CPU:
// two triangles a rectangle, of its corners, wound alike, adding up to its area. The
// program and the draw calls need a GL context: renderer_test draws through them.
#include "gl_pipeline.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace fingergait::render::internal {
namespace {

double twice_signed_area(const Vertex& a, const Vertex& b, const Vertex& c) {
  return static_cast<double>(b.x - a.x) * (c.y - a.y) -
         static_cast<double>(c.x - a.x) * (b.y - a.y);
}

TEST(ResolveQuads, TwoTrianglesOfEachRectangleCoverIt) {
  const std::vector<Rect> rects{{0, 0, 32, 32}, {64, 32, 100, 70}, {5, 700, 6, 701}};
  std::vector<Vertex> v{Vertex{1, 2, 0.5f, 0.1f, 0.2f, 0.3f, 0.4f}};  // kept in front
  GlPipeline::append_resolve_quads(rects, v);
  ASSERT_EQ(v.size(), 1 + 6 * rects.size());
  EXPECT_EQ(v[0].x, 1.0f);
  EXPECT_EQ(v[0].z, 0.5f);
  for (std::size_t k = 0; k < rects.size(); ++k) {
    const Rect& r = rects[k];
    const Vertex* q = v.data() + 1 + 6 * k;
    for (int i = 0; i < 6; ++i) {
      EXPECT_TRUE(q[i].x == r.x0 || q[i].x == r.x1) << k;
      EXPECT_TRUE(q[i].y == r.y0 || q[i].y == r.y1) << k;
      EXPECT_EQ(q[i].z, 0.0f);
      EXPECT_TRUE(q[i].r == 1.0f && q[i].g == 1.0f && q[i].b == 1.0f && q[i].a == 1.0f);
    }
    const double t0 = twice_signed_area(q[0], q[1], q[2]), t1 = twice_signed_area(q[3], q[4], q[5]);
    EXPECT_GT(t0 * t1, 0.0) << "rectangle " << k << ": the triangles are wound differently";
    EXPECT_DOUBLE_EQ(0.5 * (t0 + t1) * (t0 > 0 ? 1 : -1),
                     static_cast<double>(r.x1 - r.x0) * (r.y1 - r.y0));
    // A point near each corner, on neither diagonal, lies in exactly one of them.
    for (const auto& [fx, fy] : {std::pair{0.2, 0.1}, {0.9, 0.2}, {0.8, 0.9}, {0.1, 0.8}}) {
      const Vertex p{static_cast<float>(r.x0 + fx * (r.x1 - r.x0)),
                     static_cast<float>(r.y0 + fy * (r.y1 - r.y0)),
                     0,
                     0,
                     0,
                     0,
                     0};
      int inside = 0;
      for (int t = 0; t < 2; ++t) {
        const Vertex* a = q + 3 * t;
        const double s0 = twice_signed_area(a[0], a[1], p), s1 = twice_signed_area(a[1], a[2], p),
                     s2 = twice_signed_area(a[2], a[0], p);
        inside += (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0);
      }
      EXPECT_EQ(inside, 1) << "rectangle " << k << " at (" << fx << ", " << fy << ")";
    }
  }
  std::vector<Vertex> none;
  GlPipeline::append_resolve_quads({}, none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace fingergait::render::internal
