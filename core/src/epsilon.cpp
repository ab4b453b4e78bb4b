#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"

namespace fingergait {

double epsilon_l1(std::span<const Wrench> w, double rho) {
  return force_closure(w) ? epsilon_l1_of_force_closure(w, rho) : 0.0;
}

double epsilon_l1_of_force_closure(std::span<const Wrench> w, double rho) {
  const double eps = epsilon_l1_capped(w, rho, std::numeric_limits<double>::infinity());
  return std::isfinite(eps) ? eps : 0.0;
}

double epsilon_l1_capped(std::span<const Wrench> w, double rho, double cap) {
  FINGERGAIT_DEMAND(cap > 0.0);
  // The wrenches in force units: moments divided by ρ.
  std::vector<Vec3> v;
  v.reserve(w.size());
  double scale = 0.0;
  for (const Wrench& x : w) {
    v.emplace_back(x.x(), x.y(), x.z() / rho);
    scale = std::max(scale, v.back().norm());
  }
  const double plane_tol = 1e-12 * scale;
  const double area_tol = 1e-14 * scale * scale;
  const std::size_t m = v.size();
  double best = cap;
  // Every facet of the hull lies in a plane through three of the points with all other
  // points on its origin side; ε is the smallest origin-to-facet distance.
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = a + 1; b < m; ++b) {
      for (std::size_t c = b + 1; c < m; ++c) {
        Vec3 normal = (v[b] - v[a]).cross(v[c] - v[a]);
        // A plane clearly no nearer than best is passed over before the square root: the
        // test below decides the rest, so the value found does not depend on this one.
        const double len2 = normal.squaredNorm();
        if (const double o = normal.dot(v[a]); o * o > 1.000001 * best * best * len2) continue;
        const double len = std::sqrt(len2);
        if (len <= area_tol) continue;
        normal /= len;
        const double offset = normal.dot(v[a]);
        if (std::abs(offset) >= best) continue;
        // A facet: every point on one side of the plane, the origin on the other — or, for a
        // plane through the origin (within plane_tol: a grasp at the edge of force closure),
        // on either. The side is not taken from offset's sign alone, which rounding decides
        // for such a plane.
        bool below = true, above = true;
        for (std::size_t k = 0; k < m && (below || above); ++k) {
          const double d = normal.dot(v[k]) - offset;
          below = below && d <= plane_tol;
          above = above && d >= -plane_tol;
        }
        if ((below && offset >= -plane_tol) || (above && offset <= plane_tol))
          best = std::abs(offset);
      }
    }
  }
  return best;
}

}  // namespace fingergait
