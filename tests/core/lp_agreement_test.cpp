// Tests core/src/force_closure.cpp against the independent GLPK linear-programming test on
// 100,800 random grasps: n = 2 … 8, four shapes, four friction coefficients.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench.h"
#include "support/exact_oracle.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

// An egg-shaped convex outline for the spline curve.
std::vector<Vec2> egg_points() {
  std::vector<Vec2> p;
  for (int k = 0; k < 40; ++k) {
    const double u = kTwoPi * k / 40;
    p.emplace_back(3.0 * std::cos(u) + 0.4 * std::cos(2 * u), 2.0 * std::sin(u));
  }
  return p;
}

TEST(LpAgreement, RandomGraspsAgreeWithGlpk) {
  const std::shared_ptr<const Curve> shapes[] = {make_ellipse(4, 2.5), make_circle(1.0),
                                                 make_superellipse(3, 2, 4),
                                                 make_point_spline(egg_points(), "egg")};
  const double mus[] = {0.1, 0.3, 0.6, 1.0};
  test_support::Rng rng(41);
  int grasps = 0, fc_count = 0, near_boundary = 0;
  for (int n = 2; n <= 8; ++n) {
    for (const auto& shape : shapes) {
      for (const double mu : mus) {
        for (int k = 0; k < 900; ++k) {
          const auto q = test_support::random_contacts(rng, n, 1e-3);
          const std::vector<Wrench> w = grasp_map(*shape, q, mu);
          const bool def31 = force_closure_def31(w);
          ASSERT_EQ(force_closure_fast(w), def31);
          const double margin = test_support::lp_force_closure_margin(w);
          if (std::fabs(margin) < 1e-7) {
            // Too close to an FC-surface for a floating-point LP: exact rationals decide.
            ++near_boundary;
            ASSERT_EQ(def31, test_support::exact_force_closure(w));
          } else {
            ASSERT_EQ(def31, test_support::lp_force_closure(w))
                << shape->spec() << " mu " << mu << " n " << n << " grasp " << k;
          }
          ++grasps;
          fc_count += def31;
        }
      }
    }
  }
  std::printf("%d grasps, %d force-closure, %d decided by exact arithmetic near a surface\n",
              grasps, fc_count, near_boundary);
  EXPECT_GE(grasps, 100000);
  EXPECT_GT(fc_count, grasps / 5);
  EXPECT_LT(fc_count, grasps * 4 / 5);
}

}  // namespace
}  // namespace fingergait
