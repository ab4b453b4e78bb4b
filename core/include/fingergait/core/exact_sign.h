// Exact signs of the triple scalar products (TSPs) that decide force closure.
//
//   tsp(a, b, c) = (a × b) · c = det[a b c]
//
// orient3d returns sign(det[a b c]) ∈ {−1, 0, +1} of the exact real number defined by the
// double-precision inputs. A floating-point filter decides almost every call: the
// determinant is evaluated in double together with the bound
//   |det_fl − det| ≤ (7ε + 56ε²) · perm,   perm = Σ |a_i| |b_j c_k| over the six terms,
//   ε = 2^−53 (Shewchuk 1997, orient3d error bound A),
// for entries of magnitude 2^−300 … 2^300 (or 0), where nothing underflows; with entries below
// 2^−300 (none above 2^300) the bound adds underflow's absolute error, (4 Σ|c_k| + 8) · 2^−1074
// (core/src/exact_sign.cpp: sign_past_filter). The sign is returned when |det_fl| exceeds it.
// Otherwise the determinant is recomputed exactly: for entries of magnitude 2^−300 … 2^300 (or 0)
// as the exact sum of its six triple products, each split into four doubles by error-free products
// (fma), summed by Shewchuk's Grow-Expansion (1997) — no product or sum can then underflow or
// overflow, so every step is exact and the sign is that of the largest component. Beyond that range
// (the edge wrenches A ± μB at the tiny μ that core/friction_margin.h's bisection visits: 1e-163,
// subnormals) each entry is split into its mantissa and exponent, each product of mantissas into
// four doubles the same way, and the products summed largest exponent first in groups far enough
// apart that the first group whose sum is not zero decides (exact_sign.cpp:
// orient3d_scaled). No fixed epsilon is involved anywhere.
// Inputs must be finite (asserted).
#pragma once

#include "fingergait/core/types.h"

namespace fingergait {

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c);

// The exact path alone (expansions, scaled beyond their range): the reference the filter
// must agree with.
int orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c);

// sign(c · n) where n = a × b was computed in floating point and n_abs holds the
// matching sums |a_y b_z| + |a_z b_y|, … : the filter of orient3d split so that callers
// sweeping many c against one (a, b) pay for the cross product once. Falls back to
// orient3d_exact(a, b, c) when the filter cannot decide.
struct CrossWithBound {
  Vec3 n;      // fl(a × b)
  Vec3 n_abs;  // |a_y b_z| + |a_z b_y|, |a_z b_x| + |a_x b_z|, |a_x b_y| + |a_y b_x|
};
CrossWithBound cross_with_bound(const Vec3& a, const Vec3& b);
int tsp_sign(const CrossWithBound& ab, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace fingergait
