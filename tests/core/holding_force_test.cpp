// Tests core/holding_force.h: the least holding normal force against the GLPK LP of
// tests/support (an independent simplex on the same program), refusal exactly where the
// holders are not force-closure (the LP force-closure reference), a case solved by hand,
// and the sliding contact's wrench.
#include "fingergait/core/holding_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fingergait/core/wrench.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 1,000 two-finger holds on the ellipse (4, 2.5) and a slider elsewhere on it, each with
// random μ, μ_k, normal force and slip direction: N* equals GLPK's optimum where the holders
// are force-closure, and is +∞ exactly where the LP reference says they are not.
TEST(HoldingForce, AgreesWithTheGlpkLpOnRandomTwoFingerHolds) {
  const auto curve = parse_object_spec("ellipse:4,2.5");
  test_support::Rng rng(20261215);
  const std::vector<double> mus{0.2, 0.3, 0.5, 1.0};
  int held = 0, refused = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    SCOPED_TRACE(trial);
    const test_support::RandomGrasp g = test_support::random_grasp(rng, 3, 0.4, mus);
    const std::vector<double> holders{g.q[0], g.q[1]};
    const std::vector<Wrench> w = grasp_map(*curve, holders, g.mu);
    const double mu_k = g.mu * (0.5 + 0.5 * test_support::uniform01(rng));
    const double f_n = 0.1 + 2.0 * test_support::uniform01(rng);
    const int slip = test_support::uniform_int(rng, -1, 1);
    const Wrench slider = sliding_wrench(*curve, g.q[2], f_n, mu_k, slip);
    const double n = holding_force(w, slider);
    if (!test_support::lp_force_closure(w)) {
      EXPECT_EQ(n, kInf);
      ++refused;
      continue;
    }
    ++held;
    const double reference = test_support::lp_holding_force(w, slider);
    ASSERT_TRUE(std::isfinite(reference));
    EXPECT_NEAR(n, reference, 1e-9 * std::max(1.0, reference));
  }
  // Both kinds are well represented.
  EXPECT_GT(held, 50);
  EXPECT_GT(refused, 50);
}

// Three and four holders too (C(6, 3) and C(8, 3) bases), against the same LP.
TEST(HoldingForce, AgreesWithTheGlpkLpOnMoreHolders) {
  const auto curve = parse_object_spec("superellipse:3,2,4");
  test_support::Rng rng(7);
  const std::vector<double> mus{0.2, 0.5};
  int held = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE(trial);
    const int m = 3 + trial % 2;
    const test_support::RandomGrasp g = test_support::random_grasp(rng, m + 1, 0.3, mus);
    const std::vector<double> holders(g.q.begin(), g.q.end() - 1);
    const std::vector<Wrench> w = grasp_map(*curve, holders, g.mu);
    const Wrench slider = sliding_wrench(*curve, g.q.back(), 1.0, g.mu, 1);
    const double n = holding_force(w, slider);
    if (!test_support::lp_force_closure(w)) {
      EXPECT_EQ(n, kInf);
      continue;
    }
    ++held;
    const double reference = test_support::lp_holding_force(w, slider);
    EXPECT_NEAR(n, reference, 1e-9 * std::max(1.0, reference));
  }
  EXPECT_GT(held, 100);
}

// By hand: the disk R = 1 held at u = 0 and π (μ = 0.5) and pushed at u = π/2 with normal
// force 1 and no slip: the push is (0, −1) at (0, 1), with no moment about O. The holders'
// edge forces are (−1, ±0.5) at (1, 0) and (1, ±0.5) at (−1, 0): the upward 1 must come
// from friction, at most 0.5 per unit of normal force, so the normal forces sum to at
// least 2, and 1 each (their horizontal parts and their moments ±0.5 cancel) gives 2.
TEST(HoldingForce, ADiskPushedFromAboveNeedsTwiceTheLoad) {
  const auto curve = parse_object_spec("circle:1");
  const std::vector<double> holders{0.0, kPi};
  const std::vector<Wrench> w = grasp_map(*curve, holders, 0.5);
  const Wrench push = sliding_wrench(*curve, kPi / 2, 1.0, 0.5, 0);
  EXPECT_NEAR(push(0), 0.0, 1e-15);
  EXPECT_NEAR(push(1), -1.0, 1e-15);
  EXPECT_NEAR(push(2), 0.0, 1e-15);
  EXPECT_NEAR(holding_force(w, push), 2.0, 1e-12);
  // Nothing to hold: no force.
  EXPECT_EQ(holding_force(w, Wrench::Zero()), 0.0);
}

// f = f_n (n − sign(v_t) μ_k t): the friction is on the edge opposite the slip.
TEST(HoldingForce, TheSlidingWrenchIsOnTheEdgeOppositeTheSlip) {
  const auto curve = parse_object_spec("ellipse:4,2.5");
  const double u = 0.7, f_n = 1.5, mu_k = 0.25;
  const Vec2 p = curve->point(u), n = curve->inward_normal(u), t = curve->tangent(u);
  for (const int slip : {-1, 0, 1}) {
    const Wrench w = sliding_wrench(*curve, u, f_n, mu_k, slip);
    const Vec2 f = f_n * (n - slip * mu_k * t);
    EXPECT_NEAR(w(0), f.x(), 1e-15);
    EXPECT_NEAR(w(1), f.y(), 1e-15);
    EXPECT_NEAR(w(2), cross2(p, f), 1e-14);
    // Its tangential component against the slip.
    EXPECT_NEAR(Vec2(w(0), w(1)).dot(t), -slip * mu_k * f_n, 1e-14);
  }
}

TEST(HoldingForce, RefusesNonFiniteInput) {
  const auto curve = parse_object_spec("circle:1");
  const std::vector<double> holders{0.0, kPi};
  std::vector<Wrench> w = grasp_map(*curve, holders, 0.5);
  EXPECT_THROW(holding_force(w, Wrench(std::nan(""), 0, 0)), std::invalid_argument);
  w[1](2) = kInf;
  EXPECT_THROW(holding_force(w, Wrench::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace fingergait
