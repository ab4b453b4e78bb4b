// Tests the Box2D clearance queries against analytic and brute-force distances.
#include "fingergait/sim/clearance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "fingergait/core/error.h"

namespace fingergait::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-5;  // Box2D works in float

Pose2 at(double x, double y, double theta = 0.0) { return Pose2{Vec2(x, y), theta}; }

// Distance from p to the segment [a, b].
double point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

// Distance between two disjoint convex polygons: the least vertex-to-edge distance.
double brute_force(const ConvexPolygon& a, const ConvexPolygon& b) {
  auto world = [](const ConvexPolygon& p) {
    std::vector<Vec2> w;
    for (const Vec2& v : p.p_BV) w.push_back(transform(p.X_WB, v));
    return w;
  };
  const auto wa = world(a);
  const auto wb = world(b);
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < wa.size(); ++i) {
    for (std::size_t j = 0; j < wb.size(); ++j) {
      d = std::min(d, point_segment(wa[i], wb[j], wb[(j + 1) % wb.size()]));
      d = std::min(d, point_segment(wb[j], wa[i], wa[(i + 1) % wa.size()]));
    }
  }
  return d;
}

TEST(Clearance, SquaresAtKnownDistance) {
  const ConvexPolygon a = make_box(0.5, 0.5, at(0, 0));
  const ConvexPolygon b = make_box(0.5, 0.5, at(3, 0.25));
  const DistanceResult r = distance(a, b);
  EXPECT_NEAR(r.distance, 2.0, kTol);
  EXPECT_FALSE(r.overlapping);
  EXPECT_NEAR(r.p_WA.x(), 0.5, kTol);
  EXPECT_NEAR(r.p_WB.x(), 2.5, kTol);
  EXPECT_NEAR(r.p_WA.y(), r.p_WB.y(), kTol);
  // Corner to corner along the diagonal.
  EXPECT_NEAR(clearance(a, make_box(0.5, 0.5, at(2, 2))), std::sqrt(2.0), kTol);
  // Symmetric in its arguments.
  EXPECT_NEAR(clearance(b, a), 2.0, kTol);
}

TEST(Clearance, DiskAndBox) {
  const ConvexPolygon box = make_box(0.5, 1.0, at(0, 0));
  // Facing the right side.
  EXPECT_NEAR(clearance(box, ConvexDisk{Vec2::Zero(), 0.3, at(2, 0.2)}), 1.2, kTol);
  // Facing the corner (0.5, 1).
  EXPECT_NEAR(clearance(ConvexDisk{Vec2::Zero(), 0.5, at(1.5, 3)}, box), std::sqrt(5.0) - 0.5,
              kTol);
  // A disk offset in its own body frame, the body turned by 90 degrees: centre at (3, 1).
  EXPECT_NEAR(clearance(box, ConvexDisk{Vec2(1, -1), 0.25, at(2, 0, kPi / 2)}), 2.5 - 0.25, kTol);
  // Two disks.
  EXPECT_NEAR(
      clearance(ConvexDisk{Vec2::Zero(), 1.0, at(0, 0)}, ConvexDisk{Vec2::Zero(), 1.5, at(3, 4)}),
      2.5, kTol);
}

TEST(Clearance, RotatedBoxes) {
  // A square turned by 45 degrees reaches x = sqrt(2)/2 with a vertex.
  const ConvexPolygon diamond = make_box(0.5, 0.5, at(0, 0, kPi / 4));
  EXPECT_NEAR(clearance(diamond, make_box(0.5, 0.5, at(3, 0))), 2.5 - std::sqrt(0.5), kTol);
  // Two squares turned by 45 degrees on a diagonal: parallel faces 0.5 from each centre.
  EXPECT_NEAR(clearance(diamond, make_box(0.5, 0.5, at(2, 2, kPi / 4))), 2 * std::sqrt(2.0) - 1.0,
              kTol);
  // A sweep of orientations against the brute-force vertex-edge distance.
  for (int i = 0; i < 36; ++i) {
    for (int j = 0; j < 36; j += 5) {
      const ConvexPolygon a = make_box(0.8, 0.3, at(0.1, -0.2, 2 * kPi * i / 36));
      const ConvexPolygon b = make_box(0.6, 0.2, at(1.9, 0.7, 2 * kPi * j / 36));
      EXPECT_NEAR(clearance(a, b), brute_force(a, b), kTol) << i << " " << j;
    }
  }
}

TEST(Clearance, TriangleAndOctagon) {
  // A regular octagon (8 vertices, Box2D's limit) of circumradius 1 against a triangle.
  ConvexPolygon octagon{{}, at(0, 0, 0.1)};
  for (int k = 0; k < 8; ++k) {
    octagon.p_BV.emplace_back(std::cos(2 * kPi * k / 8), std::sin(2 * kPi * k / 8));
  }
  const ConvexPolygon triangle{{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}, at(2, -0.5, 0.3)};
  EXPECT_NEAR(clearance(octagon, triangle), brute_force(octagon, triangle), kTol);
}

TEST(Clearance, OverlapGivesZero) {
  const ConvexPolygon a = make_box(0.5, 0.5, at(0, 0));
  const ConvexPolygon b = make_box(0.5, 0.5, at(0.6, 0.3, 0.4));
  const DistanceResult r = distance(a, b);
  EXPECT_TRUE(r.overlapping);
  EXPECT_EQ(r.distance, 0.0);
  EXPECT_TRUE(overlaps(a, b));
  EXPECT_EQ(clearance(a, b), 0.0);
  // Touching counts as overlapping.
  EXPECT_TRUE(overlaps(a, make_box(0.5, 0.5, at(1.0, 0.2))));
  // A disk inside a box, and two overlapping disks.
  EXPECT_TRUE(overlaps(make_box(2, 2), ConvexDisk{Vec2::Zero(), 0.5, at(0.3, 0.1)}));
  EXPECT_EQ(
      clearance(ConvexDisk{Vec2::Zero(), 1, at(0, 0)}, ConvexDisk{Vec2::Zero(), 1, at(1.5, 0)}),
      0.0);
  // Just apart is not overlapping.
  EXPECT_FALSE(overlaps(a, make_box(0.5, 0.5, at(1.001, 0.2))));
}

// Precision does not depend on where the pair sits in the world.
TEST(Clearance, FarFromTheOrigin) {
  const Vec2 far(1.0e4, -3.0e4);
  const ConvexPolygon a = make_box(0.5, 0.5, Pose2{far, 0.3});
  const ConvexPolygon b = make_box(0.5, 0.5, Pose2{far + Vec2(2.0, 0.5), -0.2});
  const ConvexPolygon a0 = make_box(0.5, 0.5, Pose2{Vec2::Zero(), 0.3});
  const ConvexPolygon b0 = make_box(0.5, 0.5, Pose2{Vec2(2.0, 0.5), -0.2});
  EXPECT_NEAR(clearance(a, b), brute_force(a0, b0), kTol);
}

TEST(Clearance, RejectsBadShapes) {
  ConvexPolygon nine{{}, {}};
  for (int k = 0; k < 9; ++k) nine.p_BV.emplace_back(std::cos(k * 0.7), std::sin(k * 0.7));
  const ConvexPolygon box = make_box(1, 1);
  EXPECT_THROW(clearance(nine, box), InputError);
  const ConvexPolygon clockwise{{Vec2(0, 0), Vec2(0, 1), Vec2(1, 0)}, {}};
  EXPECT_THROW(clearance(clockwise, box), InputError);
  const ConvexPolygon collinear{{Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)}, {}};
  EXPECT_THROW(clearance(box, collinear), InputError);
  const ConvexPolygon two{{Vec2(0, 0), Vec2(1, 0)}, {}};
  EXPECT_THROW(clearance(box, two), InputError);
  EXPECT_THROW(clearance(box, ConvexDisk{Vec2::Zero(), 0.0, at(3, 0)}), InputError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(clearance(box, ConvexDisk{Vec2::Zero(), 1.0, at(nan, 0)}), InputError);
  EXPECT_THROW(clearance(make_box(1, 1, at(0, 0, nan)), box), InputError);
  EXPECT_THROW(make_box(0, 1), InputError);
}

}  // namespace
}  // namespace fingergait::sim
