// The limit scale (limit_scale.h): its LP in (x, s) for the dense simplex.
#include "fingergait/core/limit_scale.h"

#include <stdexcept>

#include "dense_simplex.h"
#include "fingergait/core/error.h"

namespace fingergait {

LimitScale limit_scale(std::span<const Wrench> w, const Wrench& w_ext_O, const Eigen::MatrixXd& G) {
  if (w.size() % 2 != 0) throw std::invalid_argument("limit_scale: an odd number of edge wrenches");
  const auto n = static_cast<Eigen::Index>(w.size());
  if (G.cols() != n) throw std::invalid_argument("limit_scale: G must have 2m columns");
  for (const Wrench& wi : w)
    if (!wi.allFinite()) throw std::invalid_argument("limit_scale: non-finite wrench");
  if (!w_ext_O.allFinite() || !G.allFinite())
    throw std::invalid_argument("limit_scale: non-finite w_ext or G");

  // z = (x, s): W x = −w_ext; G x − s ≤ 0; min s.
  internal::LinearProgram lp;
  lp.A_eq = Eigen::MatrixXd::Zero(3, n + 1);
  for (Eigen::Index j = 0; j < n; ++j) lp.A_eq.col(j) = w[static_cast<std::size_t>(j)];
  lp.b_eq = -w_ext_O;
  lp.A_le = Eigen::MatrixXd::Zero(G.rows(), n + 1);
  lp.A_le.leftCols(n) = G;
  lp.A_le.col(n).setConstant(-1.0);
  lp.b_le = Eigen::VectorXd::Zero(G.rows());
  lp.c = Eigen::VectorXd::Zero(n + 1);
  lp.c(n) = 1.0;
  const internal::LpSolution sol = internal::solve_dense_simplex(lp);

  LimitScale out;
  if (sol.status != internal::LpStatus::optimal) return out;
  FINGERGAIT_DEMAND(sol.z.size() == n + 1);
  out.x.assign(sol.z.data(), sol.z.data() + n);
  // s* is the largest g_kᵀx at the optimum (0 without rows), taken from x itself.
  out.scale = 0.0;
  const Eigen::Map<const Eigen::VectorXd> x(out.x.data(), n);
  if (G.rows() > 0) out.scale = std::max(0.0, (G * x).maxCoeff());
  return out;
}

}  // namespace fingergait
