// Tests core/src/wrench.cpp: the edge wrenches of one contact against numbers worked by hand,
// and the grasp map of a curve against tests/support's grasp map of the ellipse, which is
// written from the formulas alone.
#include "fingergait/core/wrench.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/types.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

// A contact at p = (1, 2) with tangent (0, 1) and normal (−1, 0), μ = 0.5:
//   f+ = (−1, 0.5), τ+ = 1·0.5 − 2·(−1) = 2.5;   f− = (−1, −0.5), τ− = −0.5 + 2 = 1.5.
TEST(EdgeWrenches, HandWorkedContact) {
  const EdgeWrenches e = edge_wrenches(Vec2(1, 2), Vec2(0, 1), Vec2(-1, 0), 0.5);
  EXPECT_EQ(e.plus, Wrench(-1.0, 0.5, 2.5));
  EXPECT_EQ(e.minus, Wrench(-1.0, -0.5, 1.5));
  // Without friction both edges are the normal, its moment p × n = 0·1 − 2·(−1) = 2.
  const EdgeWrenches frictionless = edge_wrenches(Vec2(1, 2), Vec2(0, 1), Vec2(-1, 0), 0.0);
  EXPECT_EQ(frictionless.plus, Wrench(-1.0, 0.0, 2.0));
  EXPECT_EQ(frictionless.minus, frictionless.plus);
}

// On the circle of radius R every normal passes through the centre, so the moment of an edge
// force is that of its friction part alone: p × (±μ t) = ±μ R, and |f±|² = 1 + μ².
TEST(EdgeWrenches, CircleMomentsAreTheFrictionsAlone) {
  const double R = 1.75, mu = 0.4;
  const auto circle = make_circle(R);
  for (int k = 0; k < 24; ++k) {
    const double u = 0.29 * k - 1.0;
    const EdgeWrenches e = edge_wrenches(*circle, u, mu);
    EXPECT_NEAR(e.plus.z(), mu * R, 1e-14) << "u = " << u;
    EXPECT_NEAR(e.minus.z(), -mu * R, 1e-14) << "u = " << u;
    EXPECT_NEAR(e.plus.head<2>().squaredNorm(), 1.0 + mu * mu, 1e-14);
    // The normal part (f+ + f−)/2 points at the centre.
    const Vec2 n = 0.5 * (e.plus.head<2>() + e.minus.head<2>());
    EXPECT_NEAR((n + Vec2(std::cos(u), std::sin(u))).norm(), 0.0, 1e-14) << "u = " << u;
  }
}

TEST(GraspMap, EllipseColumnsMatchTheIndependentGraspMap) {
  const double a = 4.0, b = 2.5;
  const auto ellipse = make_ellipse(a, b);
  const std::vector<double> q{0.0, 1.3, 2.9, 4.4, 6.0};
  for (const double mu : {0.0, 0.3, 1.2}) {
    const std::vector<Wrench> w = grasp_map(*ellipse, q, mu);
    const std::vector<Wrench> reference = test_support::ellipse_grasp_map(a, b, mu, q);
    ASSERT_EQ(w.size(), 2 * q.size());
    ASSERT_EQ(reference.size(), w.size());
    for (std::size_t i = 0; i < w.size(); ++i)
      EXPECT_NEAR((w[i] - reference[i]).norm(), 0.0, 1e-13) << "column " << i << ", μ = " << mu;
  }
  EXPECT_TRUE(grasp_map(*ellipse, std::vector<double>{}, 0.3).empty());
}

}  // namespace
}  // namespace fingergait
