// The two-phase dense simplex method of dense_simplex.h.
#include "dense_simplex.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "fingergait/core/error.h"

namespace fingergait::internal {
namespace {

// An entry at most this in magnitude is not pivoted on (the rows are scaled to 1).
constexpr double kPivot = 1e-11;
// A variable enters when its reduced cost is below −kReducedCost (relative to the costs).
constexpr double kReducedCost = 1e-11;
// Ratios within this of the least are ties, broken by Bland's rule.
constexpr double kTie = 1e-12;
// Phase 1 ends feasible when the artificials sum to at most this times max(1, |b|∞).
constexpr double kFeasible = 1e-9;

// The rows of the problem with a coefficient, each divided by its largest |a_j|: a z = b or
// a z ≤ b (inequality), before b is made ≥ 0.
struct ScaledRows {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  std::vector<bool> inequality;
  bool feasible = true;  // false when a row without coefficients fails: 0 = b ≠ 0, 0 ≤ b < 0
};

class Tableau {
 public:
  // The rows a z + slack_i = b_i (an inequality) or a z = b_i, b ≥ 0 (each row negated
  // where b < 0, its slack then −1), with an artificial where no +1 slack can start basic.
  explicit Tableau(const ScaledRows& rows)
      : n_(static_cast<int>(rows.a.cols())), m_(static_cast<int>(rows.a.rows())) {
    int slacks = 0, artificials = 0;
    for (int i = 0; i < m_; ++i) {
      const bool inequality = rows.inequality[static_cast<std::size_t>(i)];
      slacks += inequality;
      artificials += !inequality || rows.b(i) < 0.0;
    }
    first_artificial_ = n_ + slacks;
    cols_ = first_artificial_ + artificials;
    rhs_ = cols_;
    t_ = Eigen::MatrixXd::Zero(m_ + 1, cols_ + 1);
    basis_.assign(static_cast<std::size_t>(m_), -1);
    active_.assign(static_cast<std::size_t>(m_), true);
    allowed_.assign(static_cast<std::size_t>(cols_), true);
    int slack = n_, artificial = first_artificial_;
    for (int i = 0; i < m_; ++i) {
      const double sign = rows.b(i) < 0.0 ? -1.0 : 1.0;
      t_.block(i, 0, 1, n_) = sign * rows.a.row(i);
      t_(i, rhs_) = sign * rows.b(i);
      if (rows.inequality[static_cast<std::size_t>(i)]) {
        t_(i, slack) = sign;
        if (sign > 0.0) basis_[static_cast<std::size_t>(i)] = slack;
        ++slack;
      }
      if (basis_[static_cast<std::size_t>(i)] < 0) {
        t_(i, artificial) = 1.0;
        basis_[static_cast<std::size_t>(i)] = artificial++;
      }
    }
    FINGERGAIT_DEMAND(slack == first_artificial_ && artificial == cols_);
    max_b_ = m_ > 0 ? t_.col(rhs_).head(m_).maxCoeff() : 0.0;
  }

  // Phase 1: whether the artificials reach 0; then none is left basic in a kept row, and
  // no artificial may enter again.
  bool phase1() {
    t_.row(m_).setZero();
    for (int i = 0; i < m_; ++i)
      if (is_artificial(basis(i))) t_.row(m_) -= t_.row(i);
    for (int j = first_artificial_; j < cols_; ++j) t_(m_, j) = 0.0;
    iterate(true);
    if (-t_(m_, rhs_) > kFeasible * std::max(1.0, max_b_)) return false;
    for (int i = 0; i < m_; ++i) {
      if (!is_artificial(basis(i))) continue;
      int q = -1;
      for (int j = 0; j < first_artificial_; ++j)
        if (std::abs(t_(i, j)) > kPivot && (q < 0 || std::abs(t_(i, j)) > std::abs(t_(i, q))))
          q = j;
      if (q >= 0)
        pivot(i, q);
      else
        active_[static_cast<std::size_t>(i)] = false;  // dependent on the other rows
    }
    for (int j = first_artificial_; j < cols_; ++j) allowed_[static_cast<std::size_t>(j)] = false;
    for (int i = 0; i < m_; ++i) FINGERGAIT_DEMAND(!active(i) || !is_artificial(basis(i)));
    return true;
  }

  // Phase 2 for the costs c of the first n variables: false when cᵀz is unbounded below.
  bool phase2(const Eigen::VectorXd& c) {
    t_.row(m_).setZero();
    t_.block(m_, 0, 1, n_) = c.transpose();
    for (int i = 0; i < m_; ++i)
      if (active(i) && basis(i) < n_ && c(basis(i)) != 0.0) t_.row(m_) -= c(basis(i)) * t_.row(i);
    // (An empty c, a program without variables, has no largest entry.)
    cost_scale_ = std::max(1.0, n_ > 0 ? c.cwiseAbs().maxCoeff() : 0.0);
    return iterate(false);
  }

  // The basic solution's first n variables (those of a dropped row's artificial: 0).
  Eigen::VectorXd solution() const {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n_);
    for (int i = 0; i < m_; ++i)
      if (active(i) && basis(i) < n_) z(basis(i)) = std::max(0.0, t_(i, rhs_));
    return z;
  }

 private:
  int basis(int i) const { return basis_[static_cast<std::size_t>(i)]; }
  bool active(int i) const { return active_[static_cast<std::size_t>(i)]; }
  bool is_artificial(int j) const { return j >= first_artificial_; }

  // Pivots by Bland's rule until no reduced cost is negative (true) or a column that may
  // enter has no positive entry (false: unbounded). In phase 1, which is bounded, such a
  // column (its entries all below kPivot) is passed over instead.
  bool iterate(bool phase1) {
    const int most = 50 * (m_ + cols_) + 100;
    for (int pivots = 0;; ++pivots) {
      FINGERGAIT_DEMAND(pivots < most);  // Bland's rule does not cycle
      int q = -1, r = -1;
      for (int j = 0; j < cols_ && r < 0; ++j) {
        if (!allowed_[static_cast<std::size_t>(j)] || !(t_(m_, j) < -kReducedCost * cost_scale_))
          continue;
        r = leaving_row(j);
        if (r < 0 && !phase1) return false;
        q = j;
      }
      if (r < 0) return true;
      pivot(r, q);
    }
  }

  // The row whose basic variable leaves when column q enters: of the least ratio, the first
  // basic variable among the rows that reach it; −1 when no entry of q is positive.
  int leaving_row(int q) const {
    double least = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m_; ++i)
      if (active(i) && t_(i, q) > kPivot)
        least = std::min(least, std::max(0.0, t_(i, rhs_)) / t_(i, q));
    if (least == std::numeric_limits<double>::infinity()) return -1;
    int r = -1;
    for (int i = 0; i < m_; ++i)
      if (active(i) && t_(i, q) > kPivot &&
          std::max(0.0, t_(i, rhs_)) / t_(i, q) <= least + kTie * std::max(1.0, least) &&
          (r < 0 || basis(i) < basis(r)))
        r = i;
    return r;
  }

  // Variable q enters the basis in row r.
  void pivot(int r, int q) {
    FINGERGAIT_ASSERT(r >= 0 && r < m_ && q >= 0 && q < cols_ && active(r));
    FINGERGAIT_ASSERT(std::abs(t_(r, q)) > kPivot);
    t_.row(r) /= t_(r, q);
    t_(r, q) = 1.0;
    for (int i = 0; i <= m_; ++i) {
      if (i == r || t_(i, q) == 0.0) continue;
      t_.row(i) -= t_(i, q) * t_.row(r);
      t_(i, q) = 0.0;
    }
    basis_[static_cast<std::size_t>(r)] = q;
  }

  int n_, m_;
  int first_artificial_ = 0, cols_ = 0, rhs_ = 0;
  Eigen::MatrixXd t_;  // m_ rows, then the reduced costs; the last column b
  std::vector<int> basis_;
  std::vector<bool> active_, allowed_;
  double max_b_ = 0.0;
  double cost_scale_ = 1.0;
};

void check(const LinearProgram& lp) {
  const Eigen::Index n = lp.c.size();
  if (lp.A_eq.cols() != n || lp.A_le.cols() != n || lp.A_eq.rows() != lp.b_eq.size() ||
      lp.A_le.rows() != lp.b_le.size())
    throw std::invalid_argument("solve_dense_simplex: inconsistent sizes");
  if (!lp.A_eq.allFinite() || !lp.b_eq.allFinite() || !lp.A_le.allFinite() ||
      !lp.b_le.allFinite() || !lp.c.allFinite())
    throw std::invalid_argument("solve_dense_simplex: non-finite entry");
}

// The rows of lp that have a coefficient, scaled; a row without is only checked.
ScaledRows scaled_rows(const LinearProgram& lp) {
  const Eigen::Index e = lp.A_eq.rows(), k = lp.A_le.rows(), n = lp.c.size();
  ScaledRows out;
  out.a.resize(e + k, n);
  out.b.resize(e + k);
  Eigen::Index m = 0;
  for (Eigen::Index i = 0; i < e + k; ++i) {
    const bool inequality = i >= e;
    const auto a = inequality ? lp.A_le.row(i - e) : lp.A_eq.row(i);
    const double b = inequality ? lp.b_le(i - e) : lp.b_eq(i);
    const double scale = n > 0 ? a.cwiseAbs().maxCoeff() : 0.0;
    if (scale == 0.0) {
      if (inequality ? b < 0.0 : b != 0.0) out.feasible = false;
      continue;
    }
    out.a.row(m) = a / scale;
    out.b(m) = b / scale;
    out.inequality.push_back(inequality);
    ++m;
  }
  out.a.conservativeResize(m, n);
  out.b.conservativeResize(m);
  return out;
}

}  // namespace

LpSolution solve_dense_simplex(const LinearProgram& lp) {
  check(lp);
  const ScaledRows rows = scaled_rows(lp);
  LpSolution out;
  if (!rows.feasible) return out;
  Tableau tableau(rows);
  if (!tableau.phase1()) return out;
  if (!tableau.phase2(lp.c)) {
    out.status = LpStatus::unbounded;
    return out;
  }
  out.status = LpStatus::optimal;
  out.z = tableau.solution();
  FINGERGAIT_DEMAND(out.z.size() == lp.c.size() && out.z.allFinite());
  out.value = lp.c.dot(out.z);
  return out;
}

}  // namespace fingergait::internal
