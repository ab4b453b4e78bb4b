// Tests the tessellator (render/src/tessellator.h) on the CPU: the triangles of polygons,
// disks and strokes against closed-form areas and counting identities, their winding, the
// draw calls' state and depth layers, and the tile mask's rectangles.
#include "tessellator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <vector>

namespace fingergait::render::internal {
namespace {

// A tessellator writing into its own buffers, for a 256 x 256 image.
struct Tess {
  std::vector<Vertex> v;
  std::vector<Run> runs;
  TileMask mask;
  int layer = 0;
  Tessellator t{v, runs, mask, layer};
  Tess() { mask.reset(256, 256); }
};

Vec2 at(const Vertex& v) { return Vec2(v.x, v.y); }

// Twice the signed area of triangle k (vertices 3k .. 3k + 2), in double from the floats.
double signed_area(const std::vector<Vertex>& v, std::size_t k) {
  const Vec2 a = at(v[3 * k]), b = at(v[3 * k + 1]), c = at(v[3 * k + 2]);
  return 0.5 * cross2(b - a, c - a);
}

double total_area(const std::vector<Vertex>& v, std::size_t first_triangle = 0) {
  double sum = 0.0;
  for (std::size_t k = first_triangle; k < v.size() / 3; ++k) sum += std::abs(signed_area(v, k));
  return sum;
}

// The shoelace formula.
double polygon_area(const std::vector<Vec2>& p) {
  double twice = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) twice += cross2(p[i], p[(i + 1) % p.size()]);
  return 0.5 * twice;
}

std::vector<Vec2> regular_polygon(const Vec2& c, double r, int n, double phase = 0.3) {
  std::vector<Vec2> p;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2.0 * kPi * k / n;
    p.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

// --- disk_segments, is_convex, clamped ---

// The sides are the fewest (at least 24, at most 4096) whose sagitta r (1 - cos(π/n)) is
// within 0.05 px, found here by counting up rather than by the closed form.
TEST(DiskSegments, FewestSidesWithinTheSagittaTolerance) {
  for (const double r : {0.01, 0.05, 1.0, 10.0, 20.0, 40.0, 100.0, 1000.0, 1e5}) {
    int want = 24;
    while (want < kMaxSegments && r * (1.0 - std::cos(kPi / want)) > kDiskTolerance) ++want;
    EXPECT_EQ(disk_segments(r), want) << "r = " << r;
  }
  // Hand values: r = 10 needs π / acos(0.995) = 31.4, so 32; r = 100 needs 99.3, so 100.
  EXPECT_EQ(disk_segments(10.0), 32);
  EXPECT_EQ(disk_segments(100.0), 100);
  EXPECT_EQ(disk_segments(0.0), 24);
  EXPECT_EQ(disk_segments(1e7), kMaxSegments);  // 31416 would be needed
}

TEST(IsConvex, OneWindingOfOneTurnSign) {
  const std::vector<Vec2> ccw{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)};
  EXPECT_TRUE(is_convex(ccw));
  EXPECT_TRUE(is_convex(std::vector<Vec2>(ccw.rbegin(), ccw.rend())));  // clockwise
  // A collinear vertex on a side.
  EXPECT_TRUE(is_convex({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)}));
  EXPECT_TRUE(is_convex(regular_polygon(Vec2(5, 5), 3, 200)));
  // An L: one reflex corner.
  EXPECT_FALSE(is_convex({Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)}));
  // A pentagram: every turn of one sign, but they sum to 4π (it winds twice).
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * kPi * (2 * k % 5) / 5.0;
    star.push_back(Vec2(std::cos(a), std::sin(a)));
  }
  EXPECT_FALSE(is_convex(star));
  // Too few vertices, or all on a line.
  EXPECT_FALSE(is_convex({Vec2(0, 0), Vec2(1, 1)}));
  EXPECT_FALSE(is_convex({Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)}));
}

TEST(Clamped, EachComponentInZeroOne) {
  const Color c = clamped(Color{2.0f, -1.0f, 0.25f, 1.5f});
  EXPECT_EQ(c.r, 1.0f);
  EXPECT_EQ(c.g, 0.0f);
  EXPECT_EQ(c.b, 0.25f);
  EXPECT_EQ(c.a, 1.0f);
}

// --- polygons and disks ---

// The ring of n vertices has the disk's area π r² (the shoelace formula), its vertices all
// at one circumradius from the centre, the first on the +x axis.
TEST(Circle, RingHasTheDisksArea) {
  const Vec2 c(50.5, 20.25);
  const double r = 13.7;
  for (const int n : {24, 37, 100, 4096}) {
    std::vector<Vec2> ring;
    Tessellator::circle(c, r, n, ring);
    ASSERT_EQ(ring.size(), static_cast<std::size_t>(n));
    EXPECT_NEAR(polygon_area(ring), kPi * r * r, 1e-10 * kPi * r * r) << n;
    const double big_r = (ring[0] - c).norm();
    EXPECT_GT(big_r, r);
    EXPECT_NEAR(ring[0].y(), c.y(), 1e-12);
    for (const Vec2& p : ring) EXPECT_NEAR((p - c).norm(), big_r, 1e-9);
  }
}

// A convex n-gon: n - 2 triangles (any triangulation of it has that many) of its own
// vertices, all wound as the polygon is, covering its area exactly.
TEST(Polygon, ConvexIsTriangulatedIntoNMinusTwoTrianglesOfItsArea) {
  for (const int n : {3, 4, 5, 7, 24, 100, 1001}) {
    for (const bool reversed : {false, true}) {
      std::vector<Vec2> p = regular_polygon(Vec2(128, 128), 90, n);
      if (reversed) std::reverse(p.begin(), p.end());
      Tess s;
      ASSERT_TRUE(s.t.begin(Color{0, 0, 0, 1}, false));
      s.t.polygon(p);
      s.t.end();
      ASSERT_EQ(s.v.size(), 3u * static_cast<std::size_t>(n - 2)) << n;
      const double area = polygon_area(p);
      double sum = 0.0;
      for (std::size_t k = 0; k < s.v.size() / 3; ++k) {
        const double a = signed_area(s.v, k);
        EXPECT_GT(a * area, 0.0) << "triangle " << k << " of " << n << " is folded or flat";
        sum += a;
      }
      EXPECT_NEAR(sum, area, 1e-4 * std::abs(area)) << n;  // float vertices
      for (const Vertex& v : s.v) {
        const bool vertex_of_p = std::any_of(p.begin(), p.end(), [&](const Vec2& q) {
          return std::abs(q.x() - v.x) < 1e-4 && std::abs(q.y() - v.y) < 1e-4;
        });
        EXPECT_TRUE(vertex_of_p);
      }
      ASSERT_EQ(s.runs.size(), 1u);
      EXPECT_EQ(s.runs[0].count, static_cast<int>(s.v.size()));
    }
  }
}

// A polygon that is not convex is the contract's fan from vertex 0: n - 2 triangles, each
// with vertex 0 first; for one star-shaped about vertex 0 they add up to its area.
TEST(Polygon, NonConvexIsAFanFromVertexZero) {
  const std::vector<Vec2> ell{Vec2(10, 10), Vec2(110, 10), Vec2(110, 60),
                              Vec2(60, 60), Vec2(60, 110), Vec2(10, 110)};
  Tess s;
  s.t.begin(Color{0, 0, 0, 1}, false);
  s.t.polygon(ell);
  ASSERT_EQ(s.v.size(), 3u * 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(at(s.v[3 * k]), ell[0]);
    EXPECT_EQ(at(s.v[3 * k + 1]), ell[k + 1]);
    EXPECT_EQ(at(s.v[3 * k + 2]), ell[k + 2]);
  }
  EXPECT_DOUBLE_EQ(total_area(s.v), 100.0 * 100.0 - 50.0 * 50.0);
  // Fewer than 3 points: nothing.
  Tess none;
  none.t.begin(Color{0, 0, 0, 1}, false);
  none.t.polygon({Vec2(1, 1), Vec2(5, 5)});
  EXPECT_TRUE(none.v.empty());
}

TEST(Polygon, DiskTrianglesHaveAreaPiRSquared) {
  for (const double r : {3.0, 25.0, 120.0}) {
    std::vector<Vec2> ring;
    Tessellator::circle(Vec2(128.3, 127.6), r, disk_segments(r), ring);
    Tess s;
    s.t.begin(Color{0, 0, 0, 1}, false);
    s.t.polygon(ring);
    EXPECT_NEAR(total_area(s.v), kPi * r * r, 1e-5 * kPi * r * r) << r;
  }
}

// --- strokes ---

// A straight stroke with butt ends: one quad of area L w, every corner w/2 from the line
// and within the segment along it.
TEST(Stroke, StraightSegmentIsOneQuadOfLengthTimesWidth) {
  const Vec2 a(10, 10), b(40, 50);  // L = 50
  Tess s;
  s.t.begin(Color{0, 0, 0, 1}, true);
  s.t.stroke({a, b}, 4.0, false);
  ASSERT_EQ(s.v.size(), 6u);
  EXPECT_NEAR(total_area(s.v), 50.0 * 4.0, 1e-4);
  const Vec2 d = (b - a) / 50.0;
  for (const Vertex& v : s.v) {
    EXPECT_NEAR(std::abs(cross2(d, at(v) - a)), 2.0, 1e-5);
    const double along = d.dot(at(v) - a);
    EXPECT_TRUE(std::abs(along) < 1e-5 || std::abs(along - 50.0) < 1e-5) << along;
  }
}

// A joint that turns 0.1 rad at half-width 1 is mitred: two quads (no join), each a
// trapezoid between the offset lines of its segment, so the area is exactly w (L1 + L2).
TEST(Stroke, SlightTurnIsMitredWithAreaWidthTimesLength) {
  const Vec2 a(20, 20), b(120, 20);
  const Vec2 c = b + 80.0 * Vec2(std::cos(0.1), std::sin(0.1));
  Tess s;
  s.t.begin(Color{0, 0, 0, 1}, true);
  s.t.stroke({a, b, c}, 2.0, false);
  ASSERT_EQ(s.v.size(), 12u);
  EXPECT_NEAR(total_area(s.v), 2.0 * (100.0 + 80.0), 1e-3);
  // The two quads share the miter's ends: b ± (n1 + n2) h / (1 + n1·n2).
  const Vec2 n1(0, 1), n2(-std::sin(0.1), std::cos(0.1));
  const Vec2 m = (n1 + n2) / (1.0 + n1.dot(n2));
  for (const Vec2& corner : {Vec2(b + m), Vec2(b - m)}) {
    int found = 0;
    for (const Vertex& v : s.v) found += (at(v) - corner).norm() < 1e-4;
    EXPECT_GE(found, 2) << corner.transpose();  // in both quads
  }
}

// A right angle at half-width 3 is too sharp for a miter: two butt-ended quads (2 L w) and a
// round wedge on the outer side, a fan about the joint of radius w/2 through π/2 whose
// chords stay within 0.05 px of the arc, so its area is at most the quarter disk's and at
// least that less 0.05 px times the arc's length.
TEST(Stroke, RightAngleHasQuadsAndARoundWedgeOutside) {
  for (const bool mirrored : {false, true}) {
    const double sy = mirrored ? -1.0 : 1.0;
    const Vec2 a(20, 128 + sy * -108), joint(120, 128 + sy * -108), c(120, 128 + sy * -8);
    const double w = 6.0, h = 3.0;
    Tess s;
    s.t.begin(Color{0, 0, 0, 1}, true);
    s.t.stroke({a, joint, c}, w, false);
    ASSERT_GT(s.v.size(), 12u);
    ASSERT_EQ(s.v.size() % 3, 0u);
    EXPECT_NEAR(total_area(s.v) - total_area(s.v, 4), 2.0 * 100.0 * w, 1e-3);
    const Vec2 d_in = (joint - a).normalized(), d_out = (c - joint).normalized();
    const Vec2 outside = d_in - d_out;
    double wedge = 0.0, swept = 0.0;
    for (std::size_t k = 4; k < s.v.size() / 3; ++k) {
      EXPECT_EQ(at(s.v[3 * k]), joint);
      const Vec2 p = at(s.v[3 * k + 1]) - joint, q = at(s.v[3 * k + 2]) - joint;
      EXPECT_NEAR(p.norm(), h, 1e-5);
      EXPECT_NEAR(q.norm(), h, 1e-5);
      EXPECT_GE(p.dot(outside), -1e-5);
      EXPECT_GE(q.dot(outside), -1e-5);
      const double angle = std::atan2(std::abs(cross2(p, q)), p.dot(q));
      EXPECT_LE(h * (1.0 - std::cos(0.5 * angle)), kJoinTolerance + 1e-6);
      swept += angle;
      wedge += std::abs(signed_area(s.v, k));
    }
    EXPECT_NEAR(swept, 0.5 * kPi, 1e-5);
    EXPECT_LE(wedge, 0.25 * kPi * h * h + 1e-5);
    EXPECT_GE(wedge, 0.25 * kPi * h * h - kJoinTolerance * 0.5 * kPi * h);
  }
}

// The outline of a disk's ring: every joint turns 2π/n, little enough to be mitred, so one
// quad a side (6 n vertices) and the area the perimeter times the width.
TEST(Stroke, ClosedRingOutlineIsOneMitredQuadASide) {
  const double r = 40.0, w = 2.0;
  const int n = disk_segments(r);
  std::vector<Vec2> ring;
  Tessellator::circle(Vec2(128, 128), r, n, ring);
  Tess s;
  s.t.begin(Color{0, 0, 0, 1}, true);
  s.t.stroke(ring, w, true);
  ASSERT_EQ(s.v.size(), 6u * static_cast<std::size_t>(n));
  const double side = 2.0 * (ring[0] - Vec2(128, 128)).norm() * std::sin(kPi / n);
  EXPECT_NEAR(total_area(s.v), n * side * w, 1e-4 * n * side * w);
}

// Repeated points are dropped, and so is a closing point equal to the first; a closed
// stroke of two distinct points is an open one; nothing is drawn for no width or one point.
TEST(Stroke, RepeatsAndDegenerateStrokes) {
  const Vec2 a(30, 30), b(90, 30), c(90, 100);
  const auto vertices = [](const std::vector<Vec2>& pts, double w, bool closed) {
    Tess s;
    s.t.begin(Color{0, 0, 0, 1}, true);
    s.t.stroke(pts, w, closed);
    std::vector<std::tuple<float, float>> out;
    for (const Vertex& v : s.v) out.emplace_back(v.x, v.y);
    return out;
  };
  EXPECT_EQ(vertices({a, a, b, b, c, c}, 3.0, false), vertices({a, b, c}, 3.0, false));
  EXPECT_EQ(vertices({a, b, c, a}, 3.0, true), vertices({a, b, c}, 3.0, true));
  EXPECT_NE(vertices({a, b, c}, 3.0, true), vertices({a, b, c}, 3.0, false));
  EXPECT_EQ(vertices({a, b}, 3.0, true).size(), 6u);
  EXPECT_TRUE(vertices({a, b, c}, 0.0, false).empty());
  EXPECT_TRUE(vertices({a, b, c}, -1.0, false).empty());
  EXPECT_TRUE(vertices({a, b, c}, NAN, false).empty());
  EXPECT_TRUE(vertices({a, a, a}, 3.0, false).empty());
  EXPECT_TRUE(vertices({}, 3.0, true).empty());
}

// --- runs and depth layers ---

// Opaque fills and strokes share one run without blending; a translucent fill blends
// without depth; translucent strokes blend with the depth test, each a layer nearer
// (NDC depth 1 - k 2^-19); alpha 0 starts nothing; each run counts its vertices.
TEST(Runs, StateAndDepthLayerPerShape) {
  Tess s;
  const Vec2 a(10, 10), b(50, 10), c(50, 50);
  ASSERT_TRUE(s.t.begin(Color{1, 0, 0, 1}, false));
  s.t.triangle(a, b, c);
  s.t.end();
  ASSERT_TRUE(s.t.begin(Color{0, 1, 0, 1}, true));
  s.t.stroke({a, b}, 2.0, false);
  s.t.end();
  ASSERT_EQ(s.runs.size(), 1u);
  EXPECT_EQ(s.runs[0].count, 9);
  EXPECT_FALSE(s.runs[0].blend);
  EXPECT_FALSE(s.runs[0].depth);

  ASSERT_TRUE(s.t.begin(Color{0, 0, 1, 0.5f}, false));
  s.t.triangle(a, b, c);
  s.t.end();
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_TRUE(s.runs[1].blend);
  EXPECT_FALSE(s.runs[1].depth);
  EXPECT_EQ(s.runs[1].first, 9);
  EXPECT_EQ(s.runs[1].count, 3);
  EXPECT_EQ(s.layer, 0);

  for (int k = 1; k <= 2; ++k) {
    ASSERT_TRUE(s.t.begin(Color{0, 0, 0, 0.25f}, true));
    s.t.stroke({a, b}, 2.0, false);
    s.t.end();
    EXPECT_EQ(s.layer, k);
    EXPECT_EQ(s.v.back().z, 1.0f - static_cast<float>(k) * 0x1p-19f);
  }
  ASSERT_EQ(s.runs.size(), 3u);  // both strokes in one run
  EXPECT_TRUE(s.runs[2].blend && s.runs[2].depth && !s.runs[2].clear_depth);
  EXPECT_EQ(s.runs[2].first, 12);
  EXPECT_EQ(s.runs[2].count, 12);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(s.v[i].z, 0.0f);

  EXPECT_FALSE(s.t.begin(Color{1, 1, 1, 0}, false));
  EXPECT_FALSE(s.t.begin(Color{1, 1, 1, -3}, true));
  EXPECT_EQ(s.runs.size(), 3u);
  EXPECT_EQ(s.layer, 2);

  // Colours are clamped on the vertices; alpha clamped to 1 is opaque: a new unblended run.
  ASSERT_TRUE(s.t.begin(Color{2, -1, 0.5f, 1.5f}, true));
  s.t.triangle(a, b, c);
  s.t.end();
  ASSERT_EQ(s.runs.size(), 4u);
  EXPECT_FALSE(s.runs[3].blend);
  EXPECT_EQ(s.v.back().r, 1.0f);
  EXPECT_EQ(s.v.back().g, 0.0f);
  EXPECT_EQ(s.v.back().b, 0.5f);
  EXPECT_EQ(s.v.back().a, 1.0f);
  int total = 0;
  for (const internal::Run& r : s.runs) total += r.count;
  EXPECT_EQ(total, static_cast<int>(s.v.size()));
}

// The last of the 2^19 layers is at depth 0; the next translucent stroke starts a run that
// clears the depth buffer and takes layer 1 again.
TEST(Runs, LayersStartAgainWithADepthClear) {
  Tess s;
  s.layer = kLayersPerBatch - 1;
  ASSERT_TRUE(s.t.begin(Color{0, 0, 0, 0.5f}, true));
  s.t.stroke({Vec2(1, 1), Vec2(9, 1)}, 1.0, false);
  s.t.end();
  EXPECT_EQ(s.layer, kLayersPerBatch);
  EXPECT_EQ(s.v.back().z, 0.0f);
  ASSERT_TRUE(s.t.begin(Color{0, 0, 0, 0.5f}, true));
  s.t.stroke({Vec2(1, 1), Vec2(9, 1)}, 1.0, false);
  s.t.end();
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_FALSE(s.runs[0].clear_depth);
  EXPECT_TRUE(s.runs[1].clear_depth);
  EXPECT_EQ(s.runs[1].first, 6);
  EXPECT_EQ(s.runs[1].count, 6);
  EXPECT_EQ(s.layer, 1);
  EXPECT_EQ(s.v.back().z, 1.0f - 0x1p-19f);
}

// --- the tile mask ---

// The rectangles as (x0, y0, x1, y1), sorted.
using Box = std::tuple<int, int, int, int>;
std::vector<Box> sorted_rects(TileMask& mask) {
  std::vector<Rect> r;
  mask.rects(r);
  std::vector<Box> out;
  for (const Rect& q : r) out.emplace_back(q.x0, q.y0, q.x1, q.y1);
  std::sort(out.begin(), out.end());
  return out;
}

// A 100 x 70 image has 4 x 3 tiles of 32, the last column and row cut to the image. A box
// grown by a pixel marks the tiles it touches; runs of one row that the next row repeats
// are one rectangle.
TEST(TileMask, TilesOfTheGrownBoxHandComputed) {
  TileMask mask;
  mask.reset(100, 70);
  EXPECT_TRUE(sorted_rects(mask).empty());

  mask.mark(5, 5, 10, 10);  // [4, 11]²: tile (0, 0)
  EXPECT_EQ(sorted_rects(mask), (std::vector<Box>{{0, 0, 32, 32}}));

  mask.reset(100, 70);
  mask.mark(5, 5, 31.5, 10);  // x to 32.5: tiles 0 and 1
  EXPECT_EQ(sorted_rects(mask), (std::vector<Box>{{0, 0, 64, 32}}));

  mask.reset(100, 70);
  mask.mark(95, 65, 99, 69);  // the corner tile, cut to 100 x 70
  EXPECT_EQ(sorted_rects(mask), (std::vector<Box>{{64, 64, 100, 70}}));

  mask.reset(100, 70);
  mask.mark(40, 10, 50, 50);  // column 1, rows 0 and 1: one rectangle
  EXPECT_EQ(sorted_rects(mask), (std::vector<Box>{{32, 0, 64, 64}}));

  mask.reset(100, 70);
  mask.mark(1, 1, 40, 20);   // row 0, columns 0 and 1
  mask.mark(1, 40, 20, 50);  // row 1, column 0: not the same columns
  EXPECT_EQ(sorted_rects(mask), (std::vector<Box>{{0, 0, 64, 32}, {0, 32, 32, 64}}));

  mask.reset(100, 70);
  mask.mark(-10, -10, -2, -2);  // wholly outside, more than a pixel away
  mask.mark(120, 10, 130, 20);  // right of the image
  mask.mark(-50, 80, 300, 90);  // below it
  EXPECT_TRUE(sorted_rects(mask).empty());
  mask.mark(-10, -10, -0.5, 5);  // within a pixel of the left edge: tile (0, 0)
  mask.mark(10, 40, 1e9, 45);    // across the whole of row 1
  EXPECT_EQ(sorted_rects(mask), (std::vector<Box>{{0, 0, 32, 32}, {0, 32, 100, 64}}));
}

// For many boxes: the rectangles are disjoint, lie on tile boundaries, and cover exactly
// the tiles some grown box touches (each tile's centre in one rectangle or none).
TEST(TileMask, RectanglesPartitionTheMarkedTiles) {
  const int w = 300, h = 200, nx = 10, ny = 7;
  TileMask mask;
  mask.reset(w, h);
  std::vector<int> marked(nx * ny, 0);
  unsigned seed = 12345;
  const auto next = [&seed](int m) {
    seed = seed * 1103515245u + 12345u;
    return static_cast<double>((seed >> 8) % static_cast<unsigned>(m));
  };
  for (int k = 0; k < 30; ++k) {
    const double x0 = next(w), y0 = next(h), x1 = x0 + next(90), y1 = y0 + next(50);
    mask.mark(x0, y0, x1, y1);
    for (int ty = 0; ty < ny; ++ty)
      for (int tx = 0; tx < nx; ++tx)
        if (x0 - 1 < (tx + 1) * 32 && x1 + 1 >= tx * 32 && y0 - 1 < (ty + 1) * 32 &&
            y1 + 1 >= ty * 32)
          marked[ty * nx + tx] = 1;
  }
  std::vector<Rect> rects;
  mask.rects(rects);
  ASSERT_FALSE(rects.empty());
  long area = 0;
  for (const Rect& r : rects) {
    EXPECT_EQ(r.x0 % 32, 0);
    EXPECT_EQ(r.y0 % 32, 0);
    EXPECT_TRUE(r.x1 % 32 == 0 || r.x1 == w);
    EXPECT_TRUE(r.y1 % 32 == 0 || r.y1 == h);
    area += static_cast<long>(r.x1 - r.x0) * (r.y1 - r.y0);
  }
  long marked_area = 0;
  for (int ty = 0; ty < ny; ++ty) {
    for (int tx = 0; tx < nx; ++tx) {
      const double cx = std::min(tx * 32 + 16, w - 1) + 0.5,
                   cy = std::min(ty * 32 + 16, h - 1) + 0.5;
      int in = 0;
      for (const Rect& r : rects) in += cx >= r.x0 && cx < r.x1 && cy >= r.y0 && cy < r.y1;
      EXPECT_EQ(in, marked[ty * nx + tx]) << "tile " << tx << ", " << ty;
      if (marked[ty * nx + tx])
        marked_area += static_cast<long>(std::min(32, w - tx * 32)) * std::min(32, h - ty * 32);
    }
  }
  EXPECT_EQ(area, marked_area);  // disjoint: no pixel counted twice
}

// A triangle marks the tiles of its bounding box.
TEST(TileMask, TriangleMarksItsBoundingBox) {
  Tess s;
  s.t.begin(Color{0, 0, 0, 1}, false);
  s.t.triangle(Vec2(40, 200), Vec2(100, 150), Vec2(70, 230));
  EXPECT_EQ(sorted_rects(s.mask), (std::vector<Box>{{32, 128, 128, 256}}));
}

}  // namespace
}  // namespace fingergait::render::internal
