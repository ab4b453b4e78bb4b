// Tests core/src/dense_simplex.cpp: hand cases (an unbounded and an infeasible program,
// dependent and degenerate rows, a row without coefficients); Beale's
// example, which cycles under the textbook pivot rule and must not under Bland's; dependent
// and degenerate equalities; rows scaled over eighteen orders of magnitude; the empty
// program; and random small programs against vertex enumeration, the optimum of a bounded
// LP being the best of its feasible vertices.
#include "dense_simplex.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/random_grasps.h"

namespace fingergait::internal {
namespace {

LinearProgram program(int n) {
  LinearProgram lp;
  lp.A_eq = Eigen::MatrixXd(0, n);
  lp.b_eq = Eigen::VectorXd(0);
  lp.A_le = Eigen::MatrixXd(0, n);
  lp.b_le = Eigen::VectorXd(0);
  lp.c = Eigen::VectorXd::Zero(n);
  return lp;
}

// min −z1 − z2 s.t. z1 + 2 z2 ≤ 4, 3 z1 + z2 ≤ 6: the vertex (8/5, 6/5), value −14/5; min −z1
// s.t. z1 − z2 ≤ 1 alone is unbounded.
TEST(DenseSimplex, HandCases) {
  LinearProgram lp = program(2);
  lp.A_le = (Eigen::MatrixXd(2, 2) << 1, 2, 3, 1).finished();
  lp.b_le = Eigen::Vector2d(4, 6);
  lp.c = Eigen::Vector2d(-1, -1);
  auto s = solve_dense_simplex(lp);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_NEAR(s.z(0), 1.6, 1e-14);
  EXPECT_NEAR(s.z(1), 1.2, 1e-14);
  EXPECT_NEAR(s.value, -2.8, 1e-14);

  LinearProgram open = program(2);
  open.A_le = (Eigen::MatrixXd(1, 2) << 1, -1).finished();
  open.b_le = Eigen::VectorXd::Constant(1, 1.0);
  open.c = Eigen::Vector2d(-1, 0);
  EXPECT_EQ(solve_dense_simplex(open).status, LpStatus::unbounded);

  // z1 + z2 = 1 and z1 + z2 = 2: infeasible. z1 + z2 = 1 twice (a dependent row) and
  // −2 z1 + z2 ≤ 0: min z2 at (1, 0).
  LinearProgram clash = program(2);
  clash.A_eq = (Eigen::MatrixXd(2, 2) << 1, 1, 1, 1).finished();
  clash.b_eq = Eigen::Vector2d(1, 2);
  EXPECT_EQ(solve_dense_simplex(clash).status, LpStatus::infeasible);
  LinearProgram twice = clash;
  twice.b_eq = Eigen::Vector2d(1, 1);
  twice.A_le = (Eigen::MatrixXd(1, 2) << -2, 1).finished();
  twice.b_le = Eigen::VectorXd::Zero(1);
  twice.c = Eigen::Vector2d(0, 1);
  s = solve_dense_simplex(twice);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_NEAR(s.z(0), 1.0, 1e-14);
  EXPECT_NEAR(s.z(1), 0.0, 1e-14);
  // max z2 instead: the vertex where −2 z1 + z2 = 0, z = (1/3, 2/3).
  twice.c = Eigen::Vector2d(0, -1);
  s = solve_dense_simplex(twice);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_NEAR(s.z(0), 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(s.z(1), 2.0 / 3.0, 1e-14);

  // A row without coefficients: 0 ≤ −1 is infeasible, 0 = 0 is dropped; a negative b_le
  // needs phase 1 (z1 ≥ 2 written −z1 ≤ −2), min z1: 2.
  LinearProgram zero = program(1);
  zero.A_le = Eigen::MatrixXd::Zero(1, 1);
  zero.b_le = Eigen::VectorXd::Constant(1, -1.0);
  EXPECT_EQ(solve_dense_simplex(zero).status, LpStatus::infeasible);
  LinearProgram ge = program(1);
  ge.A_eq = Eigen::MatrixXd::Zero(1, 1);
  ge.b_eq = Eigen::VectorXd::Zero(1);
  ge.A_le = Eigen::MatrixXd::Constant(1, 1, -1.0);
  ge.b_le = Eigen::VectorXd::Constant(1, -2.0);
  ge.c = Eigen::VectorXd::Constant(1, 1.0);
  s = solve_dense_simplex(ge);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_EQ(s.z(0), 2.0);

  // Degenerate: many rows through the optimum (z1 + k z2 ≤ 1 for k = 1 … 8), max z1 + z2.
  LinearProgram degenerate = program(2);
  degenerate.A_le = Eigen::MatrixXd(8, 2);
  for (int k = 0; k < 8; ++k) degenerate.A_le.row(k) = Eigen::RowVector2d(1.0, 1.0 + k);
  degenerate.b_le = Eigen::VectorXd::Ones(8);
  degenerate.c = Eigen::Vector2d(-1, -1);
  s = solve_dense_simplex(degenerate);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_NEAR(s.value, -1.0, 1e-14);
}

// Beale (1955): min −3/4 z1 + 20 z2 − 1/2 z3 + 6 z4 subject to
//   1/4 z1 − 8 z2 − z3 + 9 z4 ≤ 0,   1/2 z1 − 12 z2 − 1/2 z3 + 3 z4 ≤ 0,   z3 ≤ 1:
// from the degenerate origin the largest-coefficient rule cycles through six bases; the
// optimum is −5/4 at (1, 0, 1, 0) (the first two rows −3/4 ≤ 0 and 0 ≤ 0 there).
TEST(DenseSimplex, BealesCyclingExample) {
  LinearProgram lp = program(4);
  lp.A_le = (Eigen::MatrixXd(3, 4) << 0.25, -8, -1, 9, 0.5, -12, -0.5, 3, 0, 0, 1, 0).finished();
  lp.b_le = Eigen::Vector3d(0, 0, 1);
  lp.c = Eigen::Vector4d(-0.75, 20, -0.5, 6);
  const LpSolution s = solve_dense_simplex(lp);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_NEAR(s.value, -1.25, 1e-14);
  EXPECT_NEAR((s.z - Eigen::Vector4d(1, 0, 1, 0)).norm(), 0.0, 1e-14);
}

TEST(DenseSimplex, DependentAndDegenerateEqualities) {
  // z1 + z2 = 1, 2 z1 + 2 z2 = 2 (the same row scaled: dropped), z1 − z2 = 0: z = (1/2, 1/2).
  LinearProgram lp = program(2);
  lp.A_eq = (Eigen::MatrixXd(3, 2) << 1, 1, 2, 2, 1, -1).finished();
  lp.b_eq = Eigen::Vector3d(1, 2, 0);
  lp.c = Eigen::Vector2d(1, 0);
  LpSolution s = solve_dense_simplex(lp);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_NEAR(s.value, 0.5, 1e-15);
  EXPECT_NEAR((s.z - Eigen::Vector2d(0.5, 0.5)).norm(), 0.0, 1e-15);
  // z1 − z2 = 0 (b = 0: its artificial ends basic at 0 and is pivoted out) and z1 + z2 ≤ 2:
  // max z1 + 3 z2 at (1, 1).
  lp = program(2);
  lp.A_eq = (Eigen::MatrixXd(1, 2) << 1, -1).finished();
  lp.b_eq = Eigen::VectorXd::Zero(1);
  lp.A_le = (Eigen::MatrixXd(1, 2) << 1, 1).finished();
  lp.b_le = Eigen::VectorXd::Constant(1, 2.0);
  lp.c = Eigen::Vector2d(-1, -3);
  s = solve_dense_simplex(lp);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_NEAR(s.value, -4.0, 1e-15);
  EXPECT_NEAR((s.z - Eigen::Vector2d(1, 1)).norm(), 0.0, 1e-15);
  // Unbounded along the equality: z1 − z2 = 1, min −z1 (z = (1 + t, t)).
  lp.b_eq(0) = 1.0;
  lp.A_le = Eigen::MatrixXd(0, 2);
  lp.b_le = Eigen::VectorXd(0);
  lp.c = Eigen::Vector2d(-1, 0);
  s = solve_dense_simplex(lp);
  EXPECT_EQ(s.status, LpStatus::unbounded);
  EXPECT_EQ(s.z.size(), 0);
  // z1 + z2 ≤ 1 and z1 + z2 ≥ 3 (written −z1 − z2 ≤ −3): infeasible.
  lp = program(2);
  lp.A_le = (Eigen::MatrixXd(2, 2) << 1, 1, -1, -1).finished();
  lp.b_le = Eigen::Vector2d(1, -3);
  s = solve_dense_simplex(lp);
  EXPECT_EQ(s.status, LpStatus::infeasible);
  EXPECT_EQ(s.z.size(), 0);
}

// Each row is divided by its largest coefficient first: 1e9 (z1 + z2) ≤ 2e9 and
// 1e-9 z1 ≤ 1e-9, whose entries would fall below the pivot tolerance unscaled, are
// z1 + z2 ≤ 2 and z1 ≤ 1: max 2 z1 + z2 at (1, 1).
TEST(DenseSimplex, RowsAreScaledBeforeTheTolerances) {
  LinearProgram lp = program(2);
  lp.A_le = (Eigen::MatrixXd(2, 2) << 1e9, 1e9, 1e-9, 0).finished();
  lp.b_le = Eigen::Vector2d(2e9, 1e-9);
  lp.c = Eigen::Vector2d(-2, -1);
  const LpSolution s = solve_dense_simplex(lp);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_NEAR(s.value, -3.0, 1e-12);
  EXPECT_NEAR((s.z - Eigen::Vector2d(1, 1)).norm(), 0.0, 1e-12);
}

TEST(DenseSimplex, EmptyProgramAndBadInput) {
  // No variables, no rows: the optimum 0 of an empty sum; a row 0 = 1 is infeasible.
  LinearProgram none = program(0);
  LpSolution s = solve_dense_simplex(none);
  ASSERT_EQ(s.status, LpStatus::optimal);
  EXPECT_EQ(s.value, 0.0);
  EXPECT_EQ(s.z.size(), 0);
  none.A_eq = Eigen::MatrixXd(1, 0);
  none.b_eq = Eigen::VectorXd::Ones(1);
  EXPECT_EQ(solve_dense_simplex(none).status, LpStatus::infeasible);

  const auto message = [](const LinearProgram& lp) {
    try {
      solve_dense_simplex(lp);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  LinearProgram lp = program(2);
  lp.A_le = Eigen::MatrixXd::Ones(1, 2);
  lp.b_le = Eigen::VectorXd::Ones(2);
  EXPECT_EQ(message(lp), "solve_dense_simplex: inconsistent sizes");
  lp = program(2);
  lp.A_eq = Eigen::MatrixXd::Ones(1, 3);
  lp.b_eq = Eigen::VectorXd::Ones(1);
  EXPECT_EQ(message(lp), "solve_dense_simplex: inconsistent sizes");
  lp = program(2);
  lp.c(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(lp), "solve_dense_simplex: non-finite entry");
  lp = program(2);
  lp.A_le = Eigen::MatrixXd::Ones(1, 2);
  lp.b_le = Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity());
  EXPECT_EQ(message(lp), "solve_dense_simplex: non-finite entry");
}

// The reference for a bounded program in R³: every vertex of {A_le z ≤ b_le, z ≥ 0,
// a_eq z = b_eq}, as the solutions of three of its constraints taken as equalities (the
// equality always among them), the feasible ones compared; +∞ when none is feasible.
double best_vertex(const LinearProgram& lp) {
  std::vector<Eigen::RowVector3d> rows;
  std::vector<double> rhs;
  for (Eigen::Index i = 0; i < lp.A_le.rows(); ++i) {
    rows.emplace_back(lp.A_le.row(i));
    rhs.push_back(lp.b_le(i));
  }
  for (int j = 0; j < 3; ++j) {
    rows.push_back(-Eigen::RowVector3d::Unit(j));
    rhs.push_back(0.0);
  }
  const bool with_eq = lp.A_eq.rows() == 1;
  const auto feasible = [&](const Eigen::Vector3d& z) {
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k] * z > rhs[k] + 1e-9) return false;
    return !with_eq || std::abs(lp.A_eq.row(0) * z - lp.b_eq(0)) < 1e-9;
  };
  double best = std::numeric_limits<double>::infinity();
  const std::size_t m = rows.size();
  const auto consider = [&](const Eigen::Matrix3d& M, const Eigen::Vector3d& b) {
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
    if (!lu.isInvertible()) return;
    const Eigen::Vector3d z = lu.solve(b);
    if (feasible(z)) best = std::min(best, lp.c.dot(z));
  };
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      Eigen::Matrix3d M;
      if (with_eq) {
        M << lp.A_eq.row(0), rows[a], rows[b];
        consider(M, Eigen::Vector3d(lp.b_eq(0), rhs[a], rhs[b]));
        continue;
      }
      for (std::size_t c = b + 1; c < m; ++c) {
        M << rows[a], rows[b], rows[c];
        consider(M, Eigen::Vector3d(rhs[a], rhs[b], rhs[c]));
      }
    }
  return best;
}

// Random programs in R³ with small-integer coefficients (degenerate vertices are common),
// bounded by 0 ≤ z ≤ 4 given as rows, with and without an equality: the solver's status and
// value are the vertex enumeration's, and its z is feasible with that value.
TEST(DenseSimplex, RandomProgramsAgreeWithVertexEnumeration) {
  test_support::Rng rng(7);
  int optimal = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int k = 2 + trial % 5;
    LinearProgram lp = program(3);
    lp.A_le = Eigen::MatrixXd(k + 3, 3);
    lp.b_le = Eigen::VectorXd(k + 3);
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < 3; ++j) lp.A_le(i, j) = test_support::uniform_int(rng, -3, 3);
      lp.b_le(i) = test_support::uniform_int(rng, -2, 6);
    }
    lp.A_le.bottomRows(3) = Eigen::Matrix3d::Identity();
    lp.b_le.tail(3).setConstant(4.0);
    for (int j = 0; j < 3; ++j) lp.c(j) = test_support::uniform_int(rng, -4, 4);
    if (trial % 2 == 1) {
      lp.A_eq = Eigen::MatrixXd(1, 3);
      for (int j = 0; j < 3; ++j) lp.A_eq(0, j) = test_support::uniform_int(rng, -2, 2);
      lp.b_eq = Eigen::VectorXd::Constant(1, test_support::uniform_int(rng, -3, 3));
      if (lp.A_eq.isZero()) lp.A_eq(0, 0) = 1.0;
    }
    const double reference = best_vertex(lp);
    const LpSolution s = solve_dense_simplex(lp);
    SCOPED_TRACE("trial " + std::to_string(trial));
    if (!std::isfinite(reference)) {
      EXPECT_EQ(s.status, LpStatus::infeasible);
      ++infeasible;
      continue;
    }
    ASSERT_EQ(s.status, LpStatus::optimal);
    ++optimal;
    EXPECT_NEAR(s.value, reference, 1e-9);
    EXPECT_NEAR(lp.c.dot(s.z), s.value, 1e-12);
    EXPECT_GE(s.z.minCoeff(), 0.0);
    EXPECT_LE((lp.A_le * s.z - lp.b_le).maxCoeff(), 1e-9);
    if (lp.A_eq.rows() == 1) {
      EXPECT_NEAR((lp.A_eq * s.z - lp.b_eq).norm(), 0.0, 1e-9);
    }
  }
  // Both outcomes are exercised.
  EXPECT_GT(optimal, 100);
  EXPECT_GT(infeasible, 10);
}

}  // namespace
}  // namespace fingergait::internal
