#include "fingergait/core/force_closure.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "exact_sign_internal.h"
#include "fingergait/core/error.h"
#include "fingergait/core/exact_sign.h"

namespace fingergait {
namespace {

using internal::is_zero;
using internal::kAxes;
using internal::parallel_exact;

// The exact TSP signs of one pair (a, b) against many c: the cross product is formed once.
class PairSigns {
 public:
  PairSigns(const Vec3& a, const Vec3& b)
      : a_(&a),
        b_(&b),
        ab_(cross_with_bound(a, b)),
        in_range_(internal::in_filter_range(a) && internal::in_filter_range(b)) {}
  // The pair for −h = b × a.
  PairSigns reversed() const { return PairSigns(*b_, *a_); }
  int sign(const Vec3& c) const {
    if (&c == a_ || &c == b_) return 0;  // det[a, b, a] = det[a, b, b] = 0
    if (in_range_ && internal::in_filter_range(c)) {
      const int s = internal::tsp_sign_filtered(ab_, c);
      FINGERGAIT_ASSERT(s == -1 || s == 0 || s == 1 || s == 2);
      if (s != 2) return s;
    }
    return internal::sign_past_filter(ab_, *a_, *b_, c);
  }

 private:
  const Vec3* a_;
  const Vec3* b_;
  CrossWithBound ab_;
  bool in_range_;
};

// The 2-D subproblem of the incremental test: a nonzero h ⊥ w_k with h · w_j ≥ 0 for all
// j in `prefix`, if there is one. With h restricted to w_k^⊥, h · w_j = h · π(w_j) for the
// projection π onto that plane, and the orientation of two projections there is
// sign det[w_k, p, q]; so h exists iff the projections lie in a closed half-plane of w_k^⊥.
//
// Two passes keep the clockwise-most projection seen (the candidate is replaced when the
// next projection is strictly clockwise of it); if the projections lie in a closed
// half-plane the candidate ends on its clockwise boundary, and a final pass verifies that
// every projection is counter-clockwise of it or on its line. Then h = w_k × w_cur:
// h · w_j = det[w_k, w_cur, w_j] ≥ 0. A failed verification proves there is no such h.
// When every projection is zero (all w_j ∥ w_k), any h ⊥ w_k will do: w_k × e for an axis.
std::optional<PairSigns> boundary_normal(std::span<const Wrench> w, std::size_t k,
                                         std::span<const std::size_t> prefix) {
  FINGERGAIT_ASSERT(k < w.size() && !is_zero(w[k]));
  std::size_t cur = w.size();
  for (const std::size_t j : prefix)
    if (!parallel_exact(w[k], w[j])) {
      cur = j;
      break;
    }
  if (cur == w.size()) {
    for (const Vec3& e : kAxes)
      if (!parallel_exact(w[k], e)) return PairSigns(w[k], e);
    FINGERGAIT_UNREACHABLE("a nonzero wrench parallel to all three axes");
  }
  for (int pass = 0; pass < 2; ++pass) {
    PairSigns signs(w[k], w[cur]);
    for (const std::size_t j : prefix)
      if (signs.sign(w[j]) < 0) {
        cur = j;
        signs = PairSigns(w[k], w[cur]);
      }
  }
  const PairSigns h(w[k], w[cur]);
  for (const std::size_t j : prefix)
    if (h.sign(w[j]) < 0) return std::nullopt;
  return h;
}

// A fixed pseudo-random order of 0 … m−1 (the same on every call and platform).
void shuffled_order(std::size_t m, std::vector<std::size_t>& order) {
  order.resize(m);
  for (std::size_t i = 0; i < m; ++i) order[i] = i;
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  for (std::size_t i = m; i > 1; --i) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    std::swap(order[i - 1], order[state % i]);
  }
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
  // W is not force-closure iff some h ≠ 0 has h · w_j ≥ 0 for all j (a supporting plane).
  // Seidel-style incremental LP in homogeneous form: keep such an h for the wrenches seen
  // so far, always as an exact pair h = a × b; when the next w_k violates it, a valid h for
  // the longer prefix, if any, can be taken on the plane h · w_k = 0 (or is −h when every
  // earlier w_j lies on the old plane), which is the 2-D subproblem above. A prefix with
  // no valid h positively spans R³ already. In a random order the expected work is O(m).
  thread_local std::vector<std::size_t> order, prefix;
  shuffled_order(m, order);
  prefix.clear();
  std::optional<PairSigns> h;
  for (const std::size_t k : order) {
    if (is_zero(w[k])) continue;  // satisfies every h
    if (!h) {
      h = boundary_normal(w, k, {});
    } else if (h->sign(w[k]) < 0) {
      if (std::optional<PairSigns> g = boundary_normal(w, k, prefix)) {
        h = g;
      } else {
        for (const std::size_t j : prefix)
          if (h->sign(w[j]) != 0) return true;
        h = h->reversed();
      }
    }
    prefix.push_back(k);
  }
  return false;
}

bool force_closure(std::span<const Wrench> w) {
  // Definition 3.1 with its early exits is the cheaper one up to three contacts (six
  // wrenches); above that the incremental test wins, by 60× at 24 contacts
  // (bench/README.md).
  return w.size() <= 6 ? force_closure_def31(w) : force_closure_fast(w);
}

}  // namespace fingergait
