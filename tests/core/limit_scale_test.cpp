// Tests core/limit_scale.h: the limit scale against GLPK's (tests/support: lp_limit_scale) and its
// verdict against GLPK's pure feasibility LP (lp_within_limits) on random grasps, loads and limits;
// refusals. The simplex's own cases are in dense_simplex_test.cpp.
#include "fingergait/core/limit_scale.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "fingergait/core/grip_force.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using test_support::Rng;
using test_support::uniform01;

// Random limits on m contacts, as rows of L x ≤ limits: for each contact with probability
// 3/4 its normal force a + b ≤ N (N ∈ [0.2, 3)), and with probability 1/2 two "torques"
// |c⁺ a + c⁻ b| ≤ T (c± ∈ [−2, 2), T ∈ [0.2, 3)), and with probability 1/4 the total 1ᵀx ≤ H.
struct Limits {
  Eigen::MatrixXd L;
  Eigen::VectorXd limits;
  // G = the rows over their limits, for limit_scale.
  Eigen::MatrixXd G() const { return limits.cwiseInverse().asDiagonal() * L; }
};

Limits random_limits(Rng& rng, int m) {
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> limits;
  const auto row = [&] { return Eigen::RowVectorXd::Zero(2 * m).eval(); };
  for (int i = 0; i < m; ++i) {
    if (uniform01(rng) < 0.75) {
      Eigen::RowVectorXd r = row();
      r(2 * i) = r(2 * i + 1) = 1.0;
      rows.push_back(r);
      limits.push_back(0.2 + 2.8 * uniform01(rng));
    }
    if (uniform01(rng) < 0.5)
      for (int j = 0; j < 2; ++j) {
        Eigen::RowVectorXd r = row();
        r(2 * i) = 4.0 * uniform01(rng) - 2.0;
        r(2 * i + 1) = 4.0 * uniform01(rng) - 2.0;
        const double t = 0.2 + 2.8 * uniform01(rng);
        rows.push_back(r);
        limits.push_back(t);
        rows.push_back(-r);
        limits.push_back(t);
      }
  }
  if (uniform01(rng) < 0.25) {
    rows.push_back(Eigen::RowVectorXd::Ones(2 * m));
    limits.push_back(1.0 + 5.0 * uniform01(rng));
  }
  Limits out{Eigen::MatrixXd(static_cast<Eigen::Index>(rows.size()), 2 * m),
             Eigen::VectorXd(static_cast<Eigen::Index>(rows.size()))};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    out.L.row(static_cast<Eigen::Index>(k)) = rows[k];
    out.limits(static_cast<Eigen::Index>(k)) = limits[k];
  }
  return out;
}

// A random wrench: force in [−1, 1]², moment in [−2, 2].
Wrench random_load(Rng& rng) {
  return Wrench(2.0 * uniform01(rng) - 1.0, 2.0 * uniform01(rng) - 1.0, 4.0 * uniform01(rng) - 2.0);
}

// x ≥ 0 balances w_ext and meets G x ≤ s* 1, s* its largest row.
void expect_consistent(std::span<const Wrench> w, const Wrench& w_ext, const Eigen::MatrixXd& G,
                       const LimitScale& s) {
  ASSERT_EQ(s.x.size(), w.size());
  Wrench sum = Wrench::Zero();
  double size = w_ext.norm();
  for (std::size_t j = 0; j < w.size(); ++j) {
    EXPECT_GE(s.x[j], 0.0);
    sum += s.x[j] * w[j];
    size += s.x[j] * w[j].norm();
  }
  EXPECT_LE((sum + w_ext).norm(), 1e-9 * size);
  const Eigen::Map<const Eigen::VectorXd> x(s.x.data(), static_cast<Eigen::Index>(s.x.size()));
  if (G.rows() > 0) {
    EXPECT_EQ(s.scale, std::max(0.0, (G * x).maxCoeff()));
  }
}

// 2,000 grasps of 2 to 4 contacts on the ellipse (4, 2.5), μ ∈ {0.2, 0.5, 1}, a random load
// and random limits each: s* equal to GLPK's to 1e-9 relative (both +∞ where neither balances
// the load), and s* ≤ 1 exactly where GLPK's feasibility LP finds forces within the limits
// (grasps within 1e-7 of s* = 1 left out of that check: either verdict is right to rounding).
TEST(LimitScale, AgreesWithGlpkOnRandomGraspsLoadsAndLimits) {
  Rng rng(20261224);
  const double mus[] = {0.2, 0.5, 1.0};
  int finite = 0, within = 0, beyond = 0, unbalanced = 0;
  double seconds = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const int m = 2 + k % 3;
    const test_support::RandomGrasp g = test_support::random_grasp(rng, m, 0.3, mus);
    const std::vector<Wrench> w = test_support::ellipse_grasp_map(4.0, 2.5, g.mu, g.q);
    const Wrench w_ext = random_load(rng);
    const Limits lim = random_limits(rng, m);
    const Eigen::MatrixXd G = lim.G();
    SCOPED_TRACE("grasp " + std::to_string(k));
    const auto t0 = std::chrono::steady_clock::now();
    const LimitScale s = limit_scale(w, w_ext, G);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double reference = test_support::lp_limit_scale(w, w_ext, G);
    if (!std::isfinite(reference)) {
      EXPECT_EQ(s.scale, kInf);
      EXPECT_TRUE(s.x.empty());
      ++unbalanced;
      continue;
    }
    ASSERT_TRUE(std::isfinite(s.scale)) << "GLPK's s* " << reference;
    ++finite;
    expect_consistent(w, w_ext, G, s);
    EXPECT_NEAR(s.scale, reference, 1e-9 * std::max(1.0, reference));
    if (std::abs(reference - 1.0) > 1e-7) {
      const bool feasible = test_support::lp_within_limits(w, w_ext, lim.L, lim.limits);
      EXPECT_EQ(s.within(), feasible) << "s* " << s.scale;
      (feasible ? within : beyond) += 1;
    }
  }
  std::printf("%d balanced (%d within the limits, %d beyond), %d not; %.2f us a grasp\n", finite,
              within, beyond, unbalanced, 1e6 * seconds / 2000);
  EXPECT_GT(within, 200);
  EXPECT_GT(beyond, 200);
  EXPECT_GT(unbalanced, 50);
}

// Degenerate data: 2m wrenches with integer entries in [−2, 2] (zero, parallel and coplanar
// columns; ties in every ratio test), integer loads and limits: s* as GLPK's.
TEST(LimitScale, AgreesWithGlpkOnDegenerateIntegerData) {
  Rng rng(11);
  int finite = 0;
  for (int k = 0; k < 3000; ++k) {
    const int m = 2 + k % 3;
    const std::vector<Wrench> w = test_support::random_integer_wrenches(rng, 2 * m);
    const Wrench w_ext(test_support::uniform_int(rng, -2, 2), test_support::uniform_int(rng, -2, 2),
                       test_support::uniform_int(rng, -2, 2));
    Limits lim = random_limits(rng, m);
    for (Eigen::Index r = 0; r < lim.L.rows(); ++r) {
      lim.L.row(r) = lim.L.row(r).array().round();
      lim.limits(r) = std::round(lim.limits(r)) + 1.0;
    }
    const Eigen::MatrixXd G = lim.G();
    SCOPED_TRACE("set " + std::to_string(k));
    const LimitScale s = limit_scale(w, w_ext, G);
    const double reference = test_support::lp_limit_scale(w, w_ext, G);
    if (!std::isfinite(reference)) {
      EXPECT_EQ(s.scale, kInf);
      continue;
    }
    ++finite;
    ASSERT_TRUE(std::isfinite(s.scale)) << "GLPK's s* " << reference;
    expect_consistent(w, w_ext, G, s);
    EXPECT_NEAR(s.scale, reference, 1e-9 * std::max(1.0, reference));
  }
  EXPECT_GT(finite, 500);
}

// Without limit rows a balanced load has s* = 0, and w_ext = 0 gives x = 0; the grip force
// is the limit scale of the normal forces each limited to 1.
TEST(LimitScale, NoRowsAZeroLoadAndTheGripForce) {
  Rng rng(7);
  const double mus[] = {0.5};
  for (int k = 0; k < 200; ++k) {
    const test_support::RandomGrasp g = test_support::random_grasp(rng, 3, 0.3, mus);
    const std::vector<Wrench> w = test_support::ellipse_grasp_map(4.0, 2.5, g.mu, g.q);
    const Wrench w_ext = random_load(rng);
    const GripForce grip = grip_force(w, w_ext);
    const LimitScale none = limit_scale(w, w_ext, Eigen::MatrixXd(0, 6));
    EXPECT_EQ(none.scale, grip.feasible() ? 0.0 : kInf);
    Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(3, 6);
    for (int i = 0; i < 3; ++i) normals(i, 2 * i) = normals(i, 2 * i + 1) = 1.0;
    const LimitScale s = limit_scale(w, w_ext, normals);
    if (grip.feasible()) {
      EXPECT_NEAR(s.scale, grip.grip, 1e-9 * grip.grip);
    } else {
      EXPECT_EQ(s.scale, kInf);
    }
    const LimitScale zero = limit_scale(w, Wrench::Zero(), normals);
    EXPECT_EQ(zero.scale, 0.0);
  }
}

TEST(LimitScale, RefusesBadInput) {
  const std::vector<Wrench> w(4, Wrench(1.0, 0.0, 0.0));
  EXPECT_THROW(
      limit_scale(std::span<const Wrench>(w.data(), 3), Wrench::Zero(), Eigen::MatrixXd(0, 3)),
      std::invalid_argument);
  EXPECT_THROW(limit_scale(w, Wrench::Zero(), Eigen::MatrixXd(1, 3)), std::invalid_argument);
  EXPECT_THROW(limit_scale(w, Wrench(kInf, 0.0, 0.0), Eigen::MatrixXd(0, 4)),
               std::invalid_argument);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(1, 4);
  G(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(limit_scale(w, Wrench::Zero(), G), std::invalid_argument);
}

}  // namespace
}  // namespace fingergait
