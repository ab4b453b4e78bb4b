// A small dense linear program and its solver, for core's LPs of a few contacts
// (limit_scale.h). Not part of the public API; tests/core/dense_simplex_test.cpp sees it.
//
// The problem
//   min cᵀz   subject to   A_eq z = b_eq,   A_le z ≤ b_le,   z ≥ 0,
// z ∈ Rⁿ, is solved by the two-phase primal simplex method on a dense tableau. Each row is
// first divided by its largest coefficient (a row with none is kept only as the condition on
// its right-hand side), then put in the form a z (+ slack) = b with b ≥ 0; an equality, and an
// inequality whose b was negative, get an artificial variable. Phase 1 minimises the sum of
// the artificials (feasible iff it reaches 0, to 1e-9 of the largest |b|); artificials left in
// the basis at 0 are pivoted out where their row has a coefficient of another variable, and
// the row is dropped as dependent where it has none. Phase 2 minimises cᵀz from that basis.
// Both phases pivot by Bland's rule (the entering variable the first with a negative reduced
// cost, the leaving one the first of the least ratio), which cannot cycle, so the method ends
// after finitely many pivots; entries below 1e-11 are not pivoted on. The solution is the
// last basis's, read from the tableau (its rounding grows with the pivots: within 1e-9 of
// GLPK's on the tests' problems of up to 24 rows).
//
// Sizes: meant for tens of rows and columns (a pivot costs rows × columns); the cost is a
// few pivots per row for the LPs of limit_scale.h.
#pragma once

#include <Eigen/Core>

namespace fingergait::internal {

struct LinearProgram {
  Eigen::MatrixXd A_eq;  // E × n
  Eigen::VectorXd b_eq;  // E
  Eigen::MatrixXd A_le;  // K × n
  Eigen::VectorXd b_le;  // K
  Eigen::VectorXd c;     // n
};

enum class LpStatus { optimal, infeasible, unbounded };

struct LpSolution {
  LpStatus status = LpStatus::infeasible;
  double value = 0.0;  // cᵀz at the optimum
  Eigen::VectorXd z;   // the optimal z (n entries); empty unless optimal
};

// The solution of `lp`. Throws std::invalid_argument for inconsistent sizes or a non-finite
// entry.
LpSolution solve_dense_simplex(const LinearProgram& lp);

}  // namespace fingergait::internal
