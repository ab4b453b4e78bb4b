#include "fingergait/core/force_closure.h"

#include <cstddef>

#include "exact_sign_internal.h"
#include "fingergait/core/exact_sign.h"

namespace fingergait {
namespace {

const Vec3 kAxes[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};

// w_i × w_j = 0 exactly. Component k of a × b is det[a b e_k].
bool parallel_exact(const Vec3& a, const Vec3& b) {
  for (const Vec3& e : kAxes)
    if (orient3d(a, b, e) != 0) return false;
  return true;
}

bool is_zero(const Vec3& v) { return v.x() == 0.0 && v.y() == 0.0 && v.z() == 0.0; }

// The exact TSP signs of one pair (a, b) against many c: the cross product is formed once.
class PairSigns {
 public:
  PairSigns(const Vec3& a, const Vec3& b)
      : a_(&a), b_(&b), ab_(cross_with_bound(a, b)),
        in_range_(internal::in_filter_range(a) && internal::in_filter_range(b)) {}
  int sign(const Vec3& c) const {
    if (in_range_ && internal::in_filter_range(c)) {
      const int s = internal::tsp_sign_filtered(ab_, c);
      if (s != 2) return s;
    }
    return orient3d_exact(*a_, *b_, c);
  }

 private:
  const Vec3* a_;
  const Vec3* b_;
  CrossWithBound ab_;
  bool in_range_;
};

// Do the projections of w onto the plane w_i^⊥ lie in a closed half-plane of it? The
// orientation of two projections in that plane is sign det[w_i, p, q]. `start` is an
// index whose projection is not zero.
//
// Two passes keep the clockwise-most vector seen (replace the candidate when the next
// vector is strictly clockwise of it); if the projections lie in a closed half-plane the
// candidate ends on its clockwise boundary, and the final pass verifies that every
// projection is counter-clockwise of it or on its line. A failed verification proves
// there is no such half-plane, since a passed one exhibits it.
bool projections_in_half_plane(std::span<const Wrench> w, std::size_t i, std::size_t start) {
  const std::size_t m = w.size();
  std::size_t cur = start;
  for (int pass = 0; pass < 2; ++pass) {
    PairSigns signs(w[i], w[cur]);
    for (std::size_t k = 0; k < m; ++k) {
      if (k == i || k == cur) continue;
      if (signs.sign(w[k]) < 0) {
        cur = k;
        signs = PairSigns(w[i], w[cur]);
      }
    }
  }
  const PairSigns signs(w[i], w[cur]);
  for (std::size_t k = 0; k < m; ++k)
    if (k != i && k != cur && signs.sign(w[k]) < 0) return false;
  return true;
}

}  // namespace

bool force_closure_def31(std::span<const Wrench> w) {
  const std::size_t m = w.size();
  if (m < 4) return false;  // fewer than 4 vectors never positively span R³
  bool any_plane = false;
  for (std::size_t i = 0; i + 1 < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      // FACE_ij = SameSign[(w_i × w_j) · w_k, k ≠ i, j]   (3.2)
      const PairSigns signs(w[i], w[j]);
      bool pos = false, neg = false;
      for (std::size_t k = 0; k < m && !(pos && neg); ++k) {
        if (k == i || k == j) continue;
        const int s = signs.sign(w[k]);
        pos |= s > 0;
        neg |= s < 0;
      }
      if (pos && neg) {
        any_plane = true;
        continue;
      }
      // A nonzero TSP proves w_i, w_j independent: E_ij exists and supports CO(W).
      if (pos || neg) return false;
      // All TSPs zero: W lies in the plane of w_i, w_j unless they are parallel.
      if (!parallel_exact(w[i], w[j])) return false;
    }
  }
  return any_plane;
}

bool force_closure_fast(std::span<const Wrench> w) {
  const std::size_t m = w.size();
  if (m < 4) return false;
  // A basis {w_a, w_b, w_c} of R³ from W, or W has rank ≤ 2 and is not force-closure.
  std::size_t a = 0;
  while (a < m && is_zero(w[a])) ++a;
  if (a == m) return false;
  std::size_t b = 0;
  while (b < m && (b == a || parallel_exact(w[a], w[b]))) ++b;
  if (b == m) return false;
  const PairSigns ab(w[a], w[b]);
  std::size_t c = 0;
  while (c < m && ab.sign(w[c]) == 0) ++c;
  if (c == m) return false;
  // W is not force-closure iff some supporting plane contains a nonzero w_i.
  for (std::size_t i = 0; i < m; ++i) {
    if (is_zero(w[i])) continue;
    // Some basis vector has a nonzero projection onto w_i^⊥: w_i = αw_a + βw_b + γw_c
    // with (α, β, γ) ≠ 0 and det[w_i, w_b, w_c] = αD, det[w_i, w_a, w_c] = −βD, ….
    // So w_b projects to nonzero if det[w_i, w_b, w_c] ≠ 0, and w_a does otherwise.
    const std::size_t start = orient3d(w[i], w[b], w[c]) != 0 ? b : a;
    if (projections_in_half_plane(w, i, start)) return false;
  }
  return true;
}

bool force_closure(std::span<const Wrench> w) {
  // Definition 3.1 exits early on both verdicts and wins on the small sets of real
  // hands; the O(m²) test wins from about 16 wrenches (bench/fc_bench.cpp).
  return w.size() <= 16 ? force_closure_def31(w) : force_closure_fast(w);
}

}  // namespace fingergait
