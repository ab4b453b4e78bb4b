#include "support/self_overlap.h"

#include <algorithm>
#include <cmath>

namespace fingergait::test_support {
namespace {

struct P {
  double x = 0.0, y = 0.0;
};

P operator-(P a, P b) { return {a.x - b.x, a.y - b.y}; }
double dot(P a, P b) { return a.x * b.x + a.y * b.y; }

// The distance from c to the rectangle of `width` about the segment a–b.
double disk_rect_distance(P c, P a, P b, double width) {
  const P d = b - a;
  const double len = std::sqrt(dot(d, d));
  const P t{d.x / len, d.y / len};
  const P n{-t.y, t.x};
  const double along = dot(c - a, t);
  const double across = dot(c - a, n);
  const double dx = std::max({0.0, -along, along - len});
  const double dy = std::max(0.0, std::abs(across) - 0.5 * width);
  return std::hypot(dx, dy);
}

std::array<P, 4> corners(P a, P b, double width) {
  const P d = b - a;
  const double len = std::sqrt(dot(d, d));
  const P n{-d.y / len * 0.5 * width, d.x / len * 0.5 * width};
  return {P{a.x + n.x, a.y + n.y}, P{b.x + n.x, b.y + n.y}, P{b.x - n.x, b.y - n.y},
          P{a.x - n.x, a.y - n.y}};
}

bool rects_overlap(const std::array<P, 4>& r1, const std::array<P, 4>& r2, double tol) {
  for (const auto* r : {&r1, &r2})
    for (int i = 0; i < 4; ++i) {
      const P e = (*r)[static_cast<std::size_t>((i + 1) % 4)] - (*r)[static_cast<std::size_t>(i)];
      const P axis{-e.y, e.x};
      const double norm = std::sqrt(dot(axis, axis));
      double lo1 = 1e300, hi1 = -1e300, lo2 = 1e300, hi2 = -1e300;
      for (const P& p : r1) {
        lo1 = std::min(lo1, dot(p, axis) / norm);
        hi1 = std::max(hi1, dot(p, axis) / norm);
      }
      for (const P& p : r2) {
        lo2 = std::min(lo2, dot(p, axis) / norm);
        hi2 = std::max(hi2, dot(p, axis) / norm);
      }
      if (hi1 < lo2 + tol || hi2 < lo1 + tol) return false;
    }
  return true;
}

}  // namespace

std::vector<std::string> self_overlaps(const RawFinger& f, const std::array<double, 3>& q,
                                       double tol) {
  std::array<P, 4> joint{};
  joint[0] = {f.base[0], f.base[1]};
  double phi = f.base[2];
  for (std::size_t j = 0; j < 3; ++j) {
    phi += q[j];
    joint[j + 1] = {joint[j].x + f.links[j] * std::cos(phi),
                    joint[j].y + f.links[j] * std::sin(phi)};
  }
  std::vector<std::string> out;
  const P tip = joint[3];
  if (disk_rect_distance(tip, joint[0], joint[1], f.width) < f.tip_radius - tol)
    out.emplace_back("tip/link 1");
  if (disk_rect_distance(tip, joint[1], joint[2], f.width) < f.tip_radius - tol)
    out.emplace_back("tip/link 2");
  if (rects_overlap(corners(joint[0], joint[1], f.width), corners(joint[2], joint[3], f.width),
                    tol))
    out.emplace_back("link 1/link 3");
  // Adjacent links beyond the knuckle: each rectangle without its length k at the shared
  // joint, k = (w/2) / tan(15°).
  const double knuckle = 0.5 * f.width / std::tan(15.0 * 3.14159265358979323846 / 180.0);
  const auto towards = [](P from, P to, double s) {
    const P d = to - from;
    const double len = std::sqrt(dot(d, d));
    return P{from.x + d.x * s / len, from.y + d.y * s / len};
  };
  for (std::size_t j = 0; j < 2; ++j) {
    if (!(f.links[j] > knuckle && f.links[j + 1] > knuckle)) continue;
    const P a_end = towards(joint[j + 1], joint[j], knuckle);
    const P b_start = towards(joint[j + 1], joint[j + 2], knuckle);
    if (rects_overlap(corners(joint[j], a_end, f.width), corners(b_start, joint[j + 2], f.width),
                      tol))
      out.emplace_back(j == 0 ? "link 1/link 2" : "link 2/link 3");
  }
  return out;
}

}  // namespace fingergait::test_support
