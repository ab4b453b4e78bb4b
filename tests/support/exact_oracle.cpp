// Definition 3.1 in GMP rationals (see exact_oracle.h).
#include "support/exact_oracle.h"

#include <gmpxx.h>

#include <array>
#include <stdexcept>
#include <vector>

namespace fingergait::test_support {
namespace {

using Q3 = std::array<mpq_class, 3>;

// The exact rational value of a double vector; rejects NaN and infinities.
Q3 to_rational(const Vec3& v) {
  if (!v.allFinite()) throw std::invalid_argument("exact oracle: non-finite wrench");
  return {mpq_class(v.x()), mpq_class(v.y()), mpq_class(v.z())};
}

Q3 cross(const Q3& a, const Q3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

mpq_class dot(const Q3& a, const Q3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

bool is_zero(const Q3& a) { return sgn(a[0]) == 0 && sgn(a[1]) == 0 && sgn(a[2]) == 0; }

}  // namespace

int exact_tsp_sign(const Vec3& a, const Vec3& b, const Vec3& c) {
  return sgn(dot(cross(to_rational(a), to_rational(b)), to_rational(c)));
}

bool exact_force_closure(std::span<const Wrench> w) {
  std::vector<Q3> q;
  q.reserve(w.size());
  for (const Wrench& wi : w) q.push_back(to_rational(wi));

  // Every plane E_ij through two independent wrenches; FACE_ij TRUE means E_ij supports W.
  bool any_plane = false;
  for (std::size_t i = 0; i < q.size(); ++i) {
    for (std::size_t j = i + 1; j < q.size(); ++j) {
      const Q3 n = cross(q[i], q[j]);
      if (is_zero(n)) continue;
      any_plane = true;
      bool positive = false;
      bool negative = false;
      for (std::size_t k = 0; k < q.size() && !(positive && negative); ++k) {
        if (k == i || k == j) continue;
        const int s = sgn(dot(n, q[k]));
        positive = positive || s > 0;
        negative = negative || s < 0;
      }
      if (!(positive && negative)) return false;
    }
  }
  return any_plane;
}

}  // namespace fingergait::test_support
