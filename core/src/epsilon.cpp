#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fingergait/core/force_closure.h"

namespace fingergait {

double epsilon_l1(std::span<const Wrench> w, double rho) {
  return force_closure(w) ? epsilon_l1_of_force_closure(w, rho) : 0.0;
}

double epsilon_l1_of_force_closure(std::span<const Wrench> w, double rho) {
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
  double best = std::numeric_limits<double>::infinity();
  // Every facet of the hull lies in a plane through three of the points with all other
  // points on its origin side; ε is the smallest origin-to-facet distance.
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = a + 1; b < m; ++b) {
      for (std::size_t c = b + 1; c < m; ++c) {
        Vec3 normal = (v[b] - v[a]).cross(v[c] - v[a]);
        const double len = normal.norm();
        if (len <= area_tol) continue;
        normal /= len;
        double offset = normal.dot(v[a]);
        if (offset < 0.0) {
          normal = -normal;
          offset = -offset;
        }
        if (offset >= best) continue;
        bool facet = true;
        for (std::size_t k = 0; k < m && facet; ++k) facet = normal.dot(v[k]) <= offset + plane_tol;
        if (facet) best = offset;
      }
    }
  }
  return std::isfinite(best) ? best : 0.0;
}

}  // namespace fingergait
