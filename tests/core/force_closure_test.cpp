// Tests core/src/force_closure.cpp: Definition 3.1 and the O(m²) test against hand cases,
// each other, exact rational Definition 3.1 and Nguyen's two-finger test.
#include "fingergait/core/force_closure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/wrench.h"
#include "support/exact_oracle.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

using test_support::exact_force_closure;
using test_support::Rng;

void expect_verdict(const std::vector<Wrench>& w, bool fc) {
  EXPECT_EQ(force_closure_def31(w), fc);
  EXPECT_EQ(force_closure_fast(w), fc);
  EXPECT_EQ(force_closure(w), fc);
  EXPECT_EQ(exact_force_closure(w), fc);
}

TEST(ForceClosure, HandCases) {
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  expect_verdict({x, -x, y, -y, z, -z}, true);  // antiparallel pairs: still positively spanning
  expect_verdict({x, y, z, Vec3(-1, -1, -1)}, true);
  expect_verdict({x, y, z, Vec3(-1, -1, 0)}, false);  // on a face: not force-closure
  expect_verdict({x, y, z, Vec3(-1, -1, 1)}, false);
  expect_verdict({x, -x, y, -y}, false);          // planar
  expect_verdict({x, -x, 2 * x, -3 * x}, false);  // rank 1
  expect_verdict({x, y, z}, false);               // too few
  expect_verdict({Vec3::Zero(), x, y, z, Vec3(-1, -1, -1)}, true);
  expect_verdict({Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}, false);
  expect_verdict({x, x, y, z, Vec3(-1, -1, -1), Vec3(-1, -1, -1)}, true);  // duplicates
}

TEST(ForceClosure, DegenerateIntegerSetsAgreeWithExactOracle) {
  Rng rng(11);
  int fc_count = 0;
  for (int k = 0; k < 20000; ++k) {
    const int m = 4 + k % 9;
    const std::vector<Wrench> w = test_support::random_integer_wrenches(rng, m);
    const bool expected = exact_force_closure(w);
    ASSERT_EQ(force_closure_def31(w), expected) << "set " << k;
    ASSERT_EQ(force_closure_fast(w), expected) << "set " << k;
    fc_count += expected;
  }
  EXPECT_GT(fc_count, 2000);
  EXPECT_LT(fc_count, 18000);
}

TEST(ForceClosure, BoundarySetsAreNotForceClosure) {
  Rng rng(12);
  for (int k = 0; k < 5000; ++k) {
    const std::vector<Wrench> w = test_support::random_boundary_wrenches(rng, 4 + k % 8);
    ASSERT_FALSE(force_closure_def31(w));
    ASSERT_FALSE(force_closure_fast(w));
    ASSERT_FALSE(exact_force_closure(w));
  }
}

TEST(ForceClosure, CoplanarSetsAndOneUlpAgreeWithExactOracle) {
  // Sets exactly on an FC-surface, then the combination wrench moved one ulp either way
  // in each coordinate: the verdict must be that of exact arithmetic on those doubles.
  Rng rng(13);
  for (int k = 0; k < 800; ++k) {
    std::vector<Wrench> w = test_support::random_coplanar_wrenches(rng, 4 + k % 6);
    ASSERT_EQ(force_closure_def31(w), exact_force_closure(w));
    ASSERT_EQ(force_closure_fast(w), exact_force_closure(w));
    for (std::size_t i = 0; i < w.size(); ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        for (const double dir : {-1.0, 1.0}) {
          std::vector<Wrench> v = w;
          v[i][axis] = std::nextafter(v[i][axis], dir * std::numeric_limits<double>::infinity());
          const bool expected = exact_force_closure(v);
          ASSERT_EQ(force_closure_def31(v), expected);
          ASSERT_EQ(force_closure_fast(v), expected);
        }
      }
    }
  }
}

TEST(ForceClosure, PositiveScalingKeepsTheVerdict) {
  // Scaling a wrench by a positive power of two is exact and cannot change positive
  // spanning, however extreme the scale.
  Rng rng(14);
  const auto curve = make_ellipse(4, 2.5);
  for (int k = 0; k < 2000; ++k) {
    const auto g = test_support::random_grasp(rng, 2 + k % 5, 0.05, std::vector<double>{0.3, 0.6});
    std::vector<Wrench> w = grasp_map(*curve, g.q, g.mu);
    const bool fc = force_closure(w);
    for (std::size_t i = 0; i < w.size(); ++i)
      w[i] *= std::ldexp(1.0, static_cast<int>(i % 7) * 150 - 450);
    ASSERT_EQ(force_closure_def31(w), fc);
    ASSERT_EQ(force_closure_fast(w), fc);
  }
}

TEST(ForceClosure, RealGraspsOneUlpAcrossTheBoundary) {
  // Bisect u_2 over doubles until two adjacent doubles straddle the FC boundary of a real
  // ellipse grasp: both verdicts must be those of exact arithmetic, and they differ.
  const auto curve = make_ellipse(4, 2.5);
  int boundaries = 0;
  for (int k = 0; k < 40; ++k) {
    const double u1 = 0.05 + 0.15 * k;
    auto fc_at = [&](double u2) {
      return force_closure(grasp_map(*curve, std::vector<double>{u1, u2}, 0.3));
    };
    // Scan for a verdict change, then bisect to adjacent doubles.
    double lo = u1 + 0.01;
    for (double hi = lo + 0.01; hi < u1 + kTwoPi - 0.01; lo = hi, hi += 0.01) {
      if (fc_at(lo) == fc_at(hi)) continue;
      double a = lo, b = hi;
      while (std::nextafter(a, b) != b) {
        const double mid = a + (b - a) / 2;
        if (mid == a || mid == b) break;
        (fc_at(mid) == fc_at(a) ? a : b) = mid;
      }
      for (const double u2 : {a, b}) {
        const std::vector<Wrench> w = grasp_map(*curve, std::vector<double>{u1, u2}, 0.3);
        ASSERT_EQ(force_closure_def31(w), exact_force_closure(w));
        ASSERT_EQ(force_closure_fast(w), exact_force_closure(w));
      }
      EXPECT_NE(fc_at(a), fc_at(b));
      EXPECT_EQ(std::nextafter(a, b), b) << "bisection reached adjacent doubles";
      ++boundaries;
    }
  }
  EXPECT_GE(boundaries, 30);
}

// Nguyen's test for two frictional contacts: force-closure iff the segment joining the
// contact points lies strictly inside both friction cones.
TEST(ForceClosure, NguyenTwoFingerTest) {
  Rng rng(15);
  const std::shared_ptr<const Curve> shapes[] = {make_ellipse(4, 2.5), make_circle(1.5),
                                                 make_superellipse(3, 2, 4)};
  const double mus[] = {0.1, 0.3, 0.8};
  int checked = 0, fc_count = 0;
  for (int k = 0; k < 30000; ++k) {
    const Curve& curve = *shapes[k % 3];
    const double mu = mus[(k / 3) % 3];
    const auto q = test_support::random_contacts(rng, 2, 1e-3);
    const Vec2 d = curve.point(q[1]) - curve.point(q[0]);
    const double half = std::atan(mu);
    const double a1 =
        std::acos(std::clamp(d.normalized().dot(curve.inward_normal(q[0])), -1.0, 1.0));
    const double a2 =
        std::acos(std::clamp((-d).normalized().dot(curve.inward_normal(q[1])), -1.0, 1.0));
    if (std::fabs(a1 - half) < 1e-9 || std::fabs(a2 - half) < 1e-9) continue;
    const bool nguyen = a1 < half && a2 < half;
    const std::vector<Wrench> w = grasp_map(curve, q, mu);
    ASSERT_EQ(force_closure_def31(w), nguyen)
        << curve.spec() << " mu " << mu << " q " << q[0] << "," << q[1];
    ASSERT_EQ(force_closure_fast(w), nguyen);
    ++checked;
    fc_count += nguyen;
  }
  EXPECT_GT(checked, 29000);
  EXPECT_GT(fc_count, 1000);
}

TEST(Epsilon, ZeroWhenNotForceClosureAndPositiveWhenItIs) {
  const auto curve = make_ellipse(4, 2.5);
  const std::vector<double> antipodal{0.0, 3.14159265358979};
  const std::vector<double> same_side{0.0, 0.3};
  EXPECT_GT(epsilon_l1(grasp_map(*curve, antipodal, 0.3), curve->max_radius()), 0.0);
  EXPECT_EQ(epsilon_l1(grasp_map(*curve, same_side, 0.3), curve->max_radius()), 0.0);
}

TEST(Epsilon, KnownValueForAxisWrenches) {
  // CO({±e1, ±e2, ±e3}) is the unit octahedron: the facet distance is 1/√3.
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  const std::vector<Wrench> w{x, -x, y, -y, z, -z};
  EXPECT_NEAR(epsilon_l1(w, 1.0), 1.0 / std::sqrt(3.0), 1e-15);
  // Moments are divided by ρ: z-extent 2 with ρ = 2 is the same octahedron.
  const std::vector<Wrench> w2{x, -x, y, -y, 2 * z, -2 * z};
  EXPECT_NEAR(epsilon_l1(w2, 2.0), 1.0 / std::sqrt(3.0), 1e-15);
}

TEST(Epsilon, OfForceClosureIsEpsilonOfAForceClosureSet) {
  const auto curve = make_ellipse(4, 2.5);
  int closed = 0;
  for (int i = 0; i < 400; ++i) {
    const int n = 2 + i % 4;
    std::vector<double> q;
    for (int k = 0; k < n; ++k) q.push_back(0.37 * i + 2.1 * k + 0.05 * k * k);
    const std::vector<Wrench> w = grasp_map(*curve, q, 0.1 + 0.002 * i);
    if (!force_closure(w)) continue;
    ++closed;
    EXPECT_EQ(epsilon_l1_of_force_closure(w, curve->max_radius()),
              epsilon_l1(w, curve->max_radius()));
  }
  EXPECT_GT(closed, 100);
}

// Two contacts 90° apart on a circle at μ = 1: their chord lies on both cones' edges, the
// grasp at the very edge of force closure (one rounding decides the exact test). Its margin
// is 0, and ε must say so (it was 1.0: the facet through the origin was taken facing the
// wrong way); at μ = 1.001 it is small and positive, at 0.999 zero.
TEST(Epsilon, ZeroAtTheEdgeOfForceClosure) {
  const auto curve = parse_object_spec("circle:2.98");
  const std::vector<double> u{5.497787143782138, 3.926990816987241};
  EXPECT_LT(epsilon_l1(grasp_map(*curve, u, 1.0), curve->max_radius()), 1e-9);
  const double near = epsilon_l1(grasp_map(*curve, u, 1.001), curve->max_radius());
  EXPECT_GT(near, 0.0);
  EXPECT_LT(near, 1e-3);
  EXPECT_EQ(epsilon_l1(grasp_map(*curve, u, 0.999), curve->max_radius()), 0.0);
}

TEST(Epsilon, GrowsWithFriction) {
  const auto curve = make_ellipse(4, 2.5);
  const std::vector<double> q{0.0, 2.2, 4.1};
  double last = 0.0;
  for (const double mu : {0.3, 0.5, 0.9}) {
    const double eps = epsilon_l1(grasp_map(*curve, q, mu), curve->max_radius());
    EXPECT_GT(eps, last);
    last = eps;
  }
}

}  // namespace
}  // namespace fingergait
