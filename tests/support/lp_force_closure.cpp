// The GLPK LP force-closure test (see lp_force_closure.h for the formulation).
#include "support/lp_force_closure.h"

#include <glpk.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fingergait::test_support {
namespace {

constexpr double kRankTolerance = 1e-9;
constexpr double kMarginTolerance = 1e-9;
constexpr double kGlpkTolerance = 1e-11;

struct ProbDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};
using ProbPtr = std::unique_ptr<glp_prob, ProbDeleter>;

// Every GLPK return code goes through here: 0 is success, anything else is a failure.
void check_glpk(int rc, const char* what) {
  if (rc != 0) {
    throw std::runtime_error(std::string("GLPK ") + what + " failed with code " +
                             std::to_string(rc));
  }
}

// Solves the loaded LP by the primal simplex, quiet, with tight feasibility tolerances:
// true when optimal, false when infeasible; any other outcome throws. With `exact`, the
// floating simplex only warm-starts GLPK's rational one (glp_exact), whose verdict counts.
bool solve(glp_prob* lp, bool exact = false) {
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;
  parm.tol_bnd = kGlpkTolerance;
  parm.tol_dj = kGlpkTolerance;
  check_glpk(glp_simplex(lp, &parm), "glp_simplex");
  if (exact) check_glpk(glp_exact(lp, &parm), "glp_exact");
  const int status = glp_get_status(lp);
  if (status == GLP_NOFEAS) return false;
  if (status != GLP_OPT) check_glpk(status, "glp_get_status (not optimal)");
  return true;
}

// The nonzero columns of W, each scaled to unit length.
std::vector<Vec3> normalised_columns(std::span<const Wrench> w) {
  std::vector<Vec3> cols;
  cols.reserve(w.size());
  for (const Wrench& wi : w) {
    if (!wi.allFinite()) throw std::invalid_argument("lp_force_closure: non-finite wrench");
    const double norm = wi.norm();
    if (norm > 0.0) cols.push_back(wi / norm);
  }
  return cols;
}

bool full_rank(const std::vector<Vec3>& cols) {
  if (cols.size() < 3) return false;
  Eigen::Matrix<double, 3, Eigen::Dynamic> m(3, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = cols[i];
  const Eigen::JacobiSVD<Eigen::Matrix<double, 3, Eigen::Dynamic>> svd(m);
  const Vec3 s = svd.singularValues();
  return s(2) > kRankTolerance * s(0);
}

// max t s.t. W c = 0, Σ c = 1, c_i − t ≥ 0, c ≥ 0; returns min_i c_i of the optimal
// solution, or −1 when infeasible (by the rational simplex with `exact`).
double solve_margin_lp(const std::vector<Vec3>& cols, bool exact = false) {
  const int m = static_cast<int>(cols.size());
  glp_term_out(GLP_OFF);
  ProbPtr lp(glp_create_prob());
  glp_set_obj_dir(lp.get(), GLP_MAX);

  // Rows 1–3: W c = 0; row 4: Σ c = 1; rows 5 … 4+m: c_i − t ≥ 0.
  glp_add_rows(lp.get(), 4 + m);
  for (int r = 1; r <= 3; ++r) glp_set_row_bnds(lp.get(), r, GLP_FX, 0.0, 0.0);
  glp_set_row_bnds(lp.get(), 4, GLP_FX, 1.0, 1.0);
  for (int i = 0; i < m; ++i) glp_set_row_bnds(lp.get(), 5 + i, GLP_LO, 0.0, 0.0);

  // Columns 1 … m: c_i ≥ 0; column m+1: t free, the objective.
  glp_add_cols(lp.get(), m + 1);
  for (int j = 1; j <= m; ++j) glp_set_col_bnds(lp.get(), j, GLP_LO, 0.0, 0.0);
  glp_set_col_bnds(lp.get(), m + 1, GLP_FR, 0.0, 0.0);
  glp_set_obj_coef(lp.get(), m + 1, 1.0);

  // The constraint matrix in GLPK's 1-based triplet form.
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  const auto put = [&](int r, int c, double v) {
    ia.push_back(r);
    ja.push_back(c);
    ar.push_back(v);
  };
  for (int j = 0; j < m; ++j) {
    for (int r = 0; r < 3; ++r) {
      if (cols[static_cast<std::size_t>(j)](r) != 0.0)
        put(r + 1, j + 1, cols[static_cast<std::size_t>(j)](r));
    }
    put(4, j + 1, 1.0);
    put(5 + j, j + 1, 1.0);
    put(5 + j, m + 1, -1.0);
  }
  glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());

  // Infeasible: no nonnegative null vector. Optimal: the smallest c_i of the solution.
  if (!solve(lp.get(), exact)) return -1.0;
  double t = glp_get_col_prim(lp.get(), 1);
  for (int j = 2; j <= m; ++j) t = std::min(t, glp_get_col_prim(lp.get(), j));
  return t;
}

}  // namespace

double lp_force_closure_margin(std::span<const Wrench> w) {
  const std::vector<Vec3> cols = normalised_columns(w);
  if (cols.empty()) return -1.0;
  return solve_margin_lp(cols);
}

double lp_force_closure_margin_exact(std::span<const Wrench> w) {
  const std::vector<Vec3> cols = normalised_columns(w);
  if (cols.empty()) return -1.0;
  return solve_margin_lp(cols, true);
}

double lp_holding_force(std::span<const Wrench> w, const Wrench& w_ext) {
  const int m = static_cast<int>(w.size());
  glp_term_out(GLP_OFF);
  ProbPtr lp(glp_create_prob());
  glp_set_obj_dir(lp.get(), GLP_MIN);
  // Rows 1–3: W x = −w_ext.
  glp_add_rows(lp.get(), 3);
  for (int r = 0; r < 3; ++r) glp_set_row_bnds(lp.get(), r + 1, GLP_FX, -w_ext(r), -w_ext(r));
  // Columns 1 … m: x_j ≥ 0, each costing 1.
  glp_add_cols(lp.get(), m);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int j = 0; j < m; ++j) {
    glp_set_col_bnds(lp.get(), j + 1, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp.get(), j + 1, 1.0);
    for (int r = 0; r < 3; ++r) {
      const double v = w[static_cast<std::size_t>(j)](r);
      if (!std::isfinite(v)) throw std::invalid_argument("lp_holding_force: non-finite wrench");
      if (v == 0.0) continue;
      ia.push_back(r + 1);
      ja.push_back(j + 1);
      ar.push_back(v);
    }
  }
  glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  if (!solve(lp.get())) return std::numeric_limits<double>::infinity();
  return glp_get_obj_val(lp.get());
}

double lp_grip_force(std::span<const Wrench> w, const Wrench& w_ext) {
  if (w.size() % 2 != 0) throw std::invalid_argument("lp_grip_force: odd number of wrenches");
  if (!w_ext.allFinite()) throw std::invalid_argument("lp_grip_force: non-finite w_ext");
  const int n = static_cast<int>(w.size());  // x columns
  const int contacts = n / 2;
  const int z = n + 1;  // z's column
  glp_term_out(GLP_OFF);
  ProbPtr lp(glp_create_prob());
  glp_set_obj_dir(lp.get(), GLP_MIN);
  // Rows 1–3: W x = −w_ext; rows 4 … 3+m: a_i + b_i − z ≤ 0.
  glp_add_rows(lp.get(), 3 + contacts);
  for (int r = 0; r < 3; ++r) glp_set_row_bnds(lp.get(), r + 1, GLP_FX, -w_ext(r), -w_ext(r));
  for (int i = 0; i < contacts; ++i) glp_set_row_bnds(lp.get(), 4 + i, GLP_UP, 0.0, 0.0);
  // Columns 1 … 2m: x ≥ 0 at no cost; column 2m+1: z ≥ 0, the objective.
  glp_add_cols(lp.get(), n + 1);
  for (int j = 1; j <= n + 1; ++j) glp_set_col_bnds(lp.get(), j, GLP_LO, 0.0, 0.0);
  glp_set_obj_coef(lp.get(), z, 1.0);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  const auto put = [&](int r, int c, double v) {
    ia.push_back(r);
    ja.push_back(c);
    ar.push_back(v);
  };
  for (int j = 0; j < n; ++j) {
    const Wrench& wj = w[static_cast<std::size_t>(j)];
    if (!wj.allFinite()) throw std::invalid_argument("lp_grip_force: non-finite wrench");
    for (int r = 0; r < 3; ++r)
      if (wj(r) != 0.0) put(r + 1, j + 1, wj(r));
    put(4 + j / 2, j + 1, 1.0);
  }
  for (int i = 0; i < contacts; ++i) put(4 + i, z, -1.0);
  glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  if (!solve(lp.get())) return std::numeric_limits<double>::infinity();
  return glp_get_obj_val(lp.get());
}

namespace {

// The LP x ≥ 0, W x = −w_ext, rows L x (− s) ≤ upper, for lp_limit_scale (with_s: the column
// s ≥ 0 is the objective, minimised) and lp_within_limits (no s, no objective): true when
// GLPK finds it feasible, and then s* in `scale`.
bool solve_limits(std::span<const Wrench> w, const Wrench& w_ext, const Eigen::MatrixXd& L,
                  const Eigen::VectorXd& upper, bool with_s, double& scale) {
  if (w.size() % 2 != 0) throw std::invalid_argument("lp limits: odd number of wrenches");
  const int n = static_cast<int>(w.size());
  if (L.cols() != n || L.rows() != upper.size())
    throw std::invalid_argument("lp limits: inconsistent sizes");
  if (!w_ext.allFinite() || !L.allFinite() || !upper.allFinite())
    throw std::invalid_argument("lp limits: non-finite entry");
  const int k = static_cast<int>(L.rows());
  glp_term_out(GLP_OFF);
  ProbPtr lp(glp_create_prob());
  glp_set_obj_dir(lp.get(), GLP_MIN);
  // Rows 1–3: W x = −w_ext; rows 4 … 3+k: L_k x (− s) ≤ upper_k.
  glp_add_rows(lp.get(), 3 + k);
  for (int r = 0; r < 3; ++r) glp_set_row_bnds(lp.get(), r + 1, GLP_FX, -w_ext(r), -w_ext(r));
  for (int i = 0; i < k; ++i) glp_set_row_bnds(lp.get(), 4 + i, GLP_UP, 0.0, upper(i));
  glp_add_cols(lp.get(), n + (with_s ? 1 : 0));
  for (int j = 1; j <= n + (with_s ? 1 : 0); ++j) glp_set_col_bnds(lp.get(), j, GLP_LO, 0.0, 0.0);
  if (with_s) glp_set_obj_coef(lp.get(), n + 1, 1.0);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  const auto put = [&](int r, int c, double v) {
    if (v == 0.0) return;
    ia.push_back(r);
    ja.push_back(c);
    ar.push_back(v);
  };
  for (int j = 0; j < n; ++j) {
    const Wrench& wj = w[static_cast<std::size_t>(j)];
    if (!wj.allFinite()) throw std::invalid_argument("lp limits: non-finite wrench");
    for (int r = 0; r < 3; ++r) put(r + 1, j + 1, wj(r));
    for (int i = 0; i < k; ++i) put(4 + i, j + 1, L(i, j));
  }
  if (with_s)
    for (int i = 0; i < k; ++i) put(4 + i, n + 1, -1.0);
  glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  if (!solve(lp.get())) return false;
  scale = with_s ? glp_get_obj_val(lp.get()) : 0.0;
  return true;
}

}  // namespace

double lp_limit_scale(std::span<const Wrench> w, const Wrench& w_ext, const Eigen::MatrixXd& G) {
  double scale = 0.0;
  if (!solve_limits(w, w_ext, G, Eigen::VectorXd::Zero(G.rows()), true, scale))
    return std::numeric_limits<double>::infinity();
  return scale;
}

bool lp_within_limits(std::span<const Wrench> w, const Wrench& w_ext, const Eigen::MatrixXd& L,
                      const Eigen::VectorXd& limits) {
  double unused = 0.0;
  return solve_limits(w, w_ext, L, limits, false, unused);
}

bool lp_force_closure(std::span<const Wrench> w) {
  const std::vector<Vec3> cols = normalised_columns(w);
  if (cols.size() < 4 || !full_rank(cols)) return false;
  return solve_margin_lp(cols) > kMarginTolerance;
}

}  // namespace fingergait::test_support
