// Clearance between convex bodies through Box2D 2.4's GJK distance (b2Distance).
//
// A shape is a convex polygon or a disk given in its body frame B, placed in the world by
// X_WB (frames as in fingergait/core/pose.h). distance() returns the Euclidean distance
// between the two point sets, the closest points, and whether they overlap.
//
// Limits of Box2D 2.4, stated here because callers must respect them:
//   * A polygon has 3 to b2_maxPolygonVertices = 8 vertices (the object's curve reaches
//     Box2D as several convex pieces).
//   * Box2D computes in float (unit roundoff 6e-8). Both shapes are first expressed about
//     shape a's origin, so the error of a distance is about 1e-6 relative to the size of
//     the configuration (the shapes' extent plus their separation), wherever it sits in the
//     world. Tests compare with analytic distances to 1e-5 on unit-sized shapes.
//   * Box2D's polygon skin (b2_polygonRadius = 0.01) is not used: proxies are built from the
//     vertices with radius 0, so a distance is between the true polygons.
//   * Overlap, as in b2TestOverlap, is a distance below 10 FLT_EPSILON: touching shapes
//     overlap. When shapes overlap, distance is 0 and no penetration depth is reported.
#pragma once

#include <array>
#include <variant>
#include <vector>

#include "fingergait/core/pose.h"
#include "fingergait/core/types.h"

namespace fingergait::sim {

// A convex polygon: vertices p_BV in B, counter-clockwise, strictly convex, 3 to 8 of them.
struct ConvexPolygon {
  std::vector<Vec2> p_BV;
  Pose2 X_WB;
};

// A disk of radius > 0 centred at p_BC in B.
struct ConvexDisk {
  Vec2 p_BC = Vec2::Zero();
  double radius = 0.0;
  Pose2 X_WB;
};

using ConvexShape = std::variant<ConvexPolygon, ConvexDisk>;

struct DistanceResult {
  double distance = 0.0;  // >= 0; 0 when overlapping
  bool overlapping = false;
  Vec2 p_WA = Vec2::Zero();  // closest point of a (on its boundary unless overlapping)
  Vec2 p_WB = Vec2::Zero();  // closest point of b
  int iterations = 0;        // GJK iterations
};

// The distance between a and b by b2Distance with b2Transforms. Throws InputError for a
// polygon with fewer than 3 or more than 8 vertices, one that is not strictly convex and
// counter-clockwise, a disk radius <= 0, or any non-finite number.
DistanceResult distance(const ConvexShape& a, const ConvexShape& b);

// distance(a, b).distance: the separation, 0 when the shapes overlap.
double clearance(const ConvexShape& a, const ConvexShape& b);

// distance(a, b).overlapping.
bool overlaps(const ConvexShape& a, const ConvexShape& b);

// A rectangle [-hx, hx] x [-hy, hy] in B placed by X_WB (a link or a box).
ConvexPolygon make_box(double hx, double hy, const Pose2& X_WB = {});

// A shape checked and converted to Box2D's float form once, for many queries (the
// interference checker's bodies and object pieces): distance() of two prepared shapes is
// bit for bit distance() of the shapes they were made from, without the per-query
// validation, conversion and allocation.
class PreparedShape {
 public:
  // Throws InputError as distance() does for an invalid shape.
  explicit PreparedShape(const ConvexShape& shape);
  // The box make_box(hx, hy, X_WB) and the disk ConvexDisk{p_BC, radius, X_WB}, made directly.
  static PreparedShape box(double hx, double hy, const Pose2& X_WB);
  static PreparedShape disk(const Vec2& p_BC, double radius, const Pose2& X_WB);

  const Pose2& pose() const { return X_WB_; }

 private:
  PreparedShape() = default;
  void set_pose(const Pose2& X_WB);
  friend DistanceResult distance(const PreparedShape& a, const PreparedShape& b);

  Pose2 X_WB_;
  std::array<float, 16> vertices_{};  // x0, y0, x1, y1, …: the polygon's or the disk's centre
  int count_ = 0;
  float radius_ = 0.0f;
  float sin_ = 0.0f;  // of float(theta), as Box2D's b2Rot::Set computes them
  float cos_ = 1.0f;
};

DistanceResult distance(const PreparedShape& a, const PreparedShape& b);
inline double clearance(const PreparedShape& a, const PreparedShape& b) {
  return distance(a, b).distance;
}

}  // namespace fingergait::sim
