// The inline filter behind orient3d, for core's hot loops (the atlas sweep, the
// force-closure tests). Not part of the public API.
#pragma once

#include <cmath>

#include "fingergait/core/exact_sign.h"

namespace fingergait::internal {

// The unit axes, and two exact tests on top of orient3d: a × b = 0 exactly (component k of
// a × b is det[a b e_k]), and v = 0.
inline const Vec3 kAxes[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
inline bool parallel_exact(const Vec3& a, const Vec3& b) {
  for (const Vec3& e : kAxes)
    if (orient3d(a, b, e) != 0) return false;
  return true;
}
inline bool is_zero(const Vec3& v) { return v.x() == 0.0 && v.y() == 0.0 && v.z() == 0.0; }

// Shewchuk's orient3d error bound A, (7ε + 56ε²) with ε = 2^−53.
inline constexpr double kTspErrBound = (7.0 + 56.0 * 0x1p-53) * 0x1p-53;

// The filter is valid when every nonzero input magnitude lies in [2^−300, 2^300]: then
// no product of two or three inputs underflows or overflows, and the only errors are the
// roundings the bound accounts for.
inline bool in_filter_range(double x) {
  const double a = std::fabs(x);
  return (a >= 0x1p-300 && a <= 0x1p300) || x == 0.0;
}
inline bool in_filter_range(const Vec3& v) {
  return in_filter_range(v.x()) && in_filter_range(v.y()) && in_filter_range(v.z());
}

inline CrossWithBound cross_with_bound_unchecked(const Vec3& a, const Vec3& b) {
  CrossWithBound r;
  r.n = Vec3(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
             a.x() * b.y() - a.y() * b.x());
  r.n_abs = Vec3(std::fabs(a.y() * b.z()) + std::fabs(a.z() * b.y()),
                 std::fabs(a.z() * b.x()) + std::fabs(a.x() * b.z()),
                 std::fabs(a.x() * b.y()) + std::fabs(a.y() * b.x()));
  return r;
}

// sign(det[a b c]) when decidable by the filter, else 2 ("undecided"). a, b, c must be
// in filter range, or `absolute` bound what underflow adds to the error (sign_past_filter).
inline int tsp_sign_filtered(const CrossWithBound& ab, const Vec3& c, double absolute = 0.0) {
  const double det = ab.n.x() * c.x() + ab.n.y() * c.y() + ab.n.z() * c.z();
  const double perm = ab.n_abs.x() * std::fabs(c.x()) + ab.n_abs.y() * std::fabs(c.y()) +
                      ab.n_abs.z() * std::fabs(c.z());
  const double bound = kTspErrBound * perm + absolute;
  if (det > bound) return 1;
  if (-det > bound) return -1;
  // Every term has an exact zero factor (no underflow in range; beyond it a zero perm may be
  // one that underflowed).
  if (perm == 0.0 && absolute == 0.0) return 0;
  return 2;
}

// sign(det[a b c]) where tsp_sign_filtered could not decide or does not apply (ab = a × b as
// cross_with_bound forms it): the filter with underflow's error bounded where it applies and
// decides (exact_sign.cpp), else orient3d_exact.
int sign_past_filter(const CrossWithBound& ab, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace fingergait::internal
