// The least holding normal force (holding_force.h): the LP solved by enumerating its bases.
#include "fingergait/core/holding_force.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fingergait/core/force_closure.h"

namespace fingergait {
namespace {

// x_B ≥ 0 to this fraction of the solution's size: a basis whose solution is zero in one
// entry (w_ext in the span of two columns) is kept whatever the sign of its rounding.
constexpr double kFeasibility = 1e-12;
// W_B is singular when |det W_B| falls below this fraction of the product of its columns'
// norms (the columns' sine-volume).
constexpr double kSingular = 1e-12;

}  // namespace

double holding_force(std::span<const Wrench> w, const Wrench& w_ext) {
  for (const Wrench& wi : w)
    if (!wi.allFinite()) throw std::invalid_argument("holding_force: non-finite wrench");
  if (!w_ext.allFinite()) throw std::invalid_argument("holding_force: non-finite w_ext");
  if (!force_closure(w)) return std::numeric_limits<double>::infinity();
  if (w_ext.isZero(0.0)) return 0.0;
  const Wrench target = -w_ext;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t m = w.size();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t k = j + 1; k < m; ++k) {
        Eigen::Matrix3d B;
        B << w[i], w[j], w[k];
        const double volume = w[i].norm() * w[j].norm() * w[k].norm();
        if (!(std::abs(B.determinant()) > kSingular * volume)) continue;
        const Vec3 x = B.partialPivLu().solve(target);
        const double size = x.cwiseAbs().maxCoeff();
        if (x.minCoeff() < -kFeasibility * size) continue;
        best = std::min(best, x.cwiseMax(0.0).sum());
      }
  return best;
}

Wrench sliding_wrench(const Curve& curve, double u, double normal_force, double mu_kinetic,
                      int slip_sign) {
  const Vec2 p = curve.point(u);
  const Vec2 f = normal_force * (curve.inward_normal(u) -
                                 static_cast<double>(slip_sign) * mu_kinetic * curve.tangent(u));
  return Wrench(f.x(), f.y(), cross2(p, f));
}

}  // namespace fingergait
