#include "fingergait/sim/clearance.h"

#include <box2d/b2_distance.h>
#include <box2d/b2_math.h>
#include <box2d/b2_settings.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <string>

#include "fingergait/core/error.h"

namespace fingergait::sim {

namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

bool finite(const Pose2& X) { return finite(X.p) && std::isfinite(X.theta); }

void validate(const ConvexPolygon& poly) {
  const std::size_t n = poly.p_BV.size();
  if (n < 3 || n > static_cast<std::size_t>(b2_maxPolygonVertices)) {
    throw InputError("clearance: a polygon needs 3 to " + std::to_string(b2_maxPolygonVertices) +
                     " vertices, got " + std::to_string(n));
  }
  if (!finite(poly.X_WB)) throw InputError("clearance: non-finite polygon pose");
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p0 = poly.p_BV[i];
    const Vec2& p1 = poly.p_BV[(i + 1) % n];
    const Vec2& p2 = poly.p_BV[(i + 2) % n];
    if (!finite(p0)) throw InputError("clearance: non-finite polygon vertex");
    if (!(cross2(p1 - p0, p2 - p1) > 0.0)) {
      throw InputError(
          "clearance: polygon is not strictly convex and counter-clockwise at "
          "vertex " +
          std::to_string((i + 1) % n));
    }
  }
}

void validate(const ConvexDisk& disk) {
  if (!finite(disk.p_BC) || !finite(disk.X_WB) || !std::isfinite(disk.radius)) {
    throw InputError("clearance: non-finite disk");
  }
  if (!(disk.radius > 0.0)) throw InputError("clearance: disk radius must be positive");
}

}  // namespace

PreparedShape::PreparedShape(const ConvexShape& shape) {
  if (const auto* poly = std::get_if<ConvexPolygon>(&shape)) {
    validate(*poly);
    for (std::size_t i = 0; i < poly->p_BV.size(); ++i) {
      vertices_[2 * i] = static_cast<float>(poly->p_BV[i].x());
      vertices_[2 * i + 1] = static_cast<float>(poly->p_BV[i].y());
    }
    count_ = static_cast<int>(poly->p_BV.size());
    set_pose(poly->X_WB);
  } else {
    const ConvexDisk& d = std::get<ConvexDisk>(shape);
    validate(d);
    *this = disk(d.p_BC, d.radius, d.X_WB);
  }
}

PreparedShape PreparedShape::box(double hx, double hy, const Pose2& X_WB) {
  if (!(hx > 0.0) || !(hy > 0.0) || !std::isfinite(hx) || !std::isfinite(hy)) {
    throw InputError("make_box: half-extents must be positive and finite");
  }
  if (!finite(X_WB)) throw InputError("clearance: non-finite polygon pose");
  PreparedShape s;
  const float x = static_cast<float>(hx);
  const float y = static_cast<float>(hy);
  s.vertices_ = {-x, -y, x, -y, x, y, -x, y};
  s.count_ = 4;
  s.set_pose(X_WB);
  return s;
}

PreparedShape PreparedShape::disk(const Vec2& p_BC, double radius, const Pose2& X_WB) {
  validate(ConvexDisk{p_BC, radius, X_WB});
  PreparedShape s;
  s.vertices_[0] = static_cast<float>(p_BC.x());
  s.vertices_[1] = static_cast<float>(p_BC.y());
  s.count_ = 1;
  s.radius_ = static_cast<float>(radius);
  s.set_pose(X_WB);
  return s;
}

void PreparedShape::set_pose(const Pose2& X_WB) {
  X_WB_ = X_WB;
  b2Rot q;
  q.Set(static_cast<float>(X_WB.theta));
  sin_ = q.s;
  cos_ = q.c;
}

DistanceResult distance(const PreparedShape& a, const PreparedShape& b) {
  // Both proxies about a's origin, so float sees small coordinates.
  const Vec2 origin = a.X_WB_.p;
  std::array<b2Vec2, b2_maxPolygonVertices> va;
  std::array<b2Vec2, b2_maxPolygonVertices> vb;
  b2DistanceInput input;
  const auto fill = [&](const PreparedShape& s, std::array<b2Vec2, b2_maxPolygonVertices>& v,
                        b2DistanceProxy& proxy, b2Transform& xf) {
    FINGERGAIT_ASSERT(s.count_ >= 1 && s.count_ <= b2_maxPolygonVertices);
    for (int i = 0; i < s.count_; ++i) v[i] = b2Vec2(s.vertices_[2 * i], s.vertices_[2 * i + 1]);
    proxy.Set(v.data(), s.count_, s.radius_);
    const Vec2 p = s.X_WB_.p - origin;
    xf.p = b2Vec2(static_cast<float>(p.x()), static_cast<float>(p.y()));
    xf.q.s = s.sin_;
    xf.q.c = s.cos_;
  };
  fill(a, va, input.proxyA, input.transformA);
  fill(b, vb, input.proxyB, input.transformB);
  // GJK with the radii (a disk is a point with a radius).
  input.useRadii = true;
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);
  FINGERGAIT_ASSERT(std::isfinite(output.distance));

  // Back to double, in W.
  DistanceResult r;
  r.distance = std::max(0.0, static_cast<double>(output.distance));
  r.overlapping = output.distance < 10.0f * FLT_EPSILON;
  if (r.overlapping) r.distance = 0.0;
  r.p_WA = origin + Vec2(output.pointA.x, output.pointA.y);
  r.p_WB = origin + Vec2(output.pointB.x, output.pointB.y);
  r.iterations = output.iterations;
  return r;
}

DistanceResult distance(const ConvexShape& a, const ConvexShape& b) {
  return distance(PreparedShape(a), PreparedShape(b));
}

double clearance(const ConvexShape& a, const ConvexShape& b) { return distance(a, b).distance; }

bool overlaps(const ConvexShape& a, const ConvexShape& b) { return distance(a, b).overlapping; }

ConvexPolygon make_box(double hx, double hy, const Pose2& X_WB) {
  if (!(hx > 0.0) || !(hy > 0.0) || !std::isfinite(hx) || !std::isfinite(hy)) {
    throw InputError("make_box: half-extents must be positive and finite");
  }
  return ConvexPolygon{{Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)}, X_WB};
}

}  // namespace fingergait::sim
