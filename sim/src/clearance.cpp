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

namespace fingergait {

namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

bool finite(const Pose2& X) { return finite(X.p) && std::isfinite(X.theta); }

// A Box2D proxy with its own vertex storage (b2DistanceProxy keeps a pointer) and the
// transform of the shape relative to the shifted origin.
struct Proxy {
  std::array<b2Vec2, b2_maxPolygonVertices> vertices{};
  b2DistanceProxy proxy;
  b2Transform xf;
};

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
      throw InputError("clearance: polygon is not strictly convex and counter-clockwise at "
                       "vertex " + std::to_string((i + 1) % n));
    }
  }
}

void validate(const Disk& disk) {
  if (!finite(disk.p_BC) || !finite(disk.X_WB) || !std::isfinite(disk.radius)) {
    throw InputError("clearance: non-finite disk");
  }
  if (!(disk.radius > 0.0)) throw InputError("clearance: disk radius must be positive");
}

const Pose2& pose_of(const ConvexShape& s) {
  return std::visit([](const auto& shape) -> const Pose2& { return shape.X_WB; }, s);
}

// Fills a proxy for shape s, its transform taken relative to the point `origin` in W.
void make_proxy(const ConvexShape& s, const Vec2& origin, Proxy& out) {
  const Pose2& X_WB = pose_of(s);
  const Vec2 p = X_WB.p - origin;
  out.xf.Set(b2Vec2(static_cast<float>(p.x()), static_cast<float>(p.y())),
             static_cast<float>(X_WB.theta));
  if (const auto* poly = std::get_if<ConvexPolygon>(&s)) {
    validate(*poly);
    for (std::size_t i = 0; i < poly->p_BV.size(); ++i) {
      out.vertices[i] = b2Vec2(static_cast<float>(poly->p_BV[i].x()),
                               static_cast<float>(poly->p_BV[i].y()));
    }
    out.proxy.Set(out.vertices.data(), static_cast<int32>(poly->p_BV.size()), 0.0f);
  } else {
    const Disk& disk = std::get<Disk>(s);
    validate(disk);
    out.vertices[0] = b2Vec2(static_cast<float>(disk.p_BC.x()), static_cast<float>(disk.p_BC.y()));
    out.proxy.Set(out.vertices.data(), 1, static_cast<float>(disk.radius));
  }
}

}  // namespace

DistanceResult distance(const ConvexShape& a, const ConvexShape& b) {
  // Build both proxies about a's origin, so float sees small coordinates.
  const Vec2 origin = pose_of(a).p;
  Proxy pa;
  Proxy pb;
  make_proxy(a, origin, pa);
  make_proxy(b, origin, pb);

  // GJK with the radii (a disk is a point with a radius).
  b2DistanceInput input;
  input.proxyA = pa.proxy;
  input.proxyB = pb.proxy;
  input.transformA = pa.xf;
  input.transformB = pb.xf;
  input.useRadii = true;
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);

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

double clearance(const ConvexShape& a, const ConvexShape& b) { return distance(a, b).distance; }

bool overlaps(const ConvexShape& a, const ConvexShape& b) { return distance(a, b).overlapping; }

ConvexPolygon make_box(double hx, double hy, const Pose2& X_WB) {
  if (!(hx > 0.0) || !(hy > 0.0) || !std::isfinite(hx) || !std::isfinite(hy)) {
    throw InputError("make_box: half-extents must be positive and finite");
  }
  return ConvexPolygon{{Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)}, X_WB};
}

}  // namespace fingergait
