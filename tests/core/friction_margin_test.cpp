// Tests core/friction_margin.h: μ* against a bisection on the GLPK LP force-closure test
// (tests/support, independent of the TSPs) and on the exact test, its bracket checked by
// the exact test, closed forms on the circle and the ellipse, the bounds and the refusals.
#include "fingergait/core/friction_margin.h"

#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool exact_fc(const Curve& curve, const std::vector<double>& q, double mu) {
  return force_closure(grasp_map(curve, q, mu));
}

// The transition of a monotone verdict on [0, hi] by plain bisection of the interval, to a
// relative 1e-12 (or 1e-300 absolute): the upper end, where the verdict is true.
double bisect(const std::function<bool(double)>& fc, double hi) {
  double lo = 0.0;
  while (hi - lo > 1e-12 * hi && hi > 1e-300) {
    const double mid = 0.5 * (lo + hi);
    (fc(mid) ? hi : lo) = mid;
  }
  return hi;
}

// An egg-shaped convex outline for the spline curve.
std::vector<Vec2> egg_points() {
  std::vector<Vec2> p;
  for (int k = 0; k < 40; ++k) {
    const double u = kTwoPi * k / 40;
    p.emplace_back(3.0 * std::cos(u) + 0.4 * std::cos(2 * u), 2.0 * std::sin(u));
  }
  return p;
}

struct Shape {
  std::shared_ptr<const Curve> curve;
  int grasps;  // per contact count
};

// 1,002 random grasps: 2, 3 and 4 contacts, 214 of each on the ellipse (4, 2.5) and 40 of
// each on a circle, a superellipse and a spline.
//
// The exact test's bracket: W(r (1 + 1e-9)) force-closure, W(r (1 − 1e-9)) not (r > 0);
// the search bounded at μ = 1 gives +∞ where μ* > 1 and the same μ* otherwise.
// A bisection of the exact test itself: r within 1e-9 relative of its transition.
//
// The GLPK oracle, lp_force_closure, bisected to 1e-12: its transition must be within 1e-6
// of r where the oracle is reliable. It is not near the boundary: it calls a set
// force-closure only when its LP margin t* exceeds 1e-9, and its floating simplex reports
// some feasible margin LPs infeasible when t* is below about 1e-5 (two contacts near μ*;
// lp_force_closure.h). A "yes" of the oracle comes with a solution; a "no" may be either
// of those. So where the two transitions differ by more than 1e-6, the difference must be
// the oracle's: if the LP's transition is above r, its last "no" (above r (1 + 1e-6)) must
// be force-closure by GLPK's rational simplex (lp_force_closure_margin_exact, t* > 0); if
// below, its last "yes" must not be. Such grasps are counted (a few percent).
TEST(MuCritical, AgreesWithBisectionsOfTheGlpkAndTheExactTestOnRandomGrasps) {
  const Shape shapes[] = {{make_ellipse(4, 2.5), 214},
                          {make_circle(1.5), 40},
                          {make_superellipse(3, 2, 4), 40},
                          {make_point_spline(egg_points(), "egg"), 40}};
  test_support::Rng rng(20260101);
  int grasps = 0, finite = 0, frictionless = 0, never = 0, agree = 0, oracle_limited = 0;
  int above_one = 0;
  double worst_lp = 0.0, worst_exact = 0.0;
  for (const Shape& shape : shapes) {
    const Curve& curve = *shape.curve;
    for (int n = 2; n <= 4; ++n) {
      for (int k = 0; k < shape.grasps; ++k) {
        SCOPED_TRACE(curve.spec() + " n " + std::to_string(n) + " grasp " + std::to_string(k));
        const std::vector<double> q = test_support::random_contacts(rng, n, 0.05);
        const double r = mu_critical(curve, q);
        ++grasps;
        // The same search bounded at μ = 1: +∞ above it.
        const double r1 = mu_critical(curve, q, 1.0);
        if (r > 1.0 + 1e-9) {
          EXPECT_EQ(r1, kInf);
          ++above_one;
        } else if (r < 1.0 - 1e-9) {
          EXPECT_NEAR(r1, r, 1e-9 * r);
        }
        const auto lp = [&](double mu) {
          return test_support::lp_force_closure(grasp_map(curve, q, mu));
        };
        if (!std::isfinite(r)) {
          ASSERT_EQ(r, kInf);
          EXPECT_FALSE(exact_fc(curve, q, kMuCriticalBound));
          EXPECT_FALSE(lp(kMuCriticalBound));
          ++never;
          continue;
        }
        ++finite;
        if (r == 0.0) {
          // Frictionless force closure (four contacts; on the circle only by the rounding
          // of the points, with moments of order 1e-16, beyond the LP's resolution).
          EXPECT_EQ(n, 4);
          EXPECT_TRUE(exact_fc(curve, q, 0.0));
          ++frictionless;
          if (!lp(0.0)) {
            ++oracle_limited;
            EXPECT_GT(test_support::lp_force_closure_margin_exact(grasp_map(curve, q, 0.0)), 0.0);
          }
          continue;
        }
        EXPECT_TRUE(exact_fc(curve, q, r * (1 + 1e-9)));
        EXPECT_FALSE(exact_fc(curve, q, r * (1 - 1e-9)));
        const double exact = bisect([&](double mu) { return exact_fc(curve, q, mu); }, 1e4);
        EXPECT_NEAR(r, exact, 1e-9 * r);
        worst_exact = std::max(worst_exact, std::abs(r - exact) / r);

        ASSERT_TRUE(lp(kMuCriticalBound));
        double lp_no = 0.0, lp_yes = kMuCriticalBound;
        while (lp_yes - lp_no > 1e-12 * lp_yes) {
          const double mid = 0.5 * (lp_no + lp_yes);
          (lp(mid) ? lp_yes : lp_no) = mid;
        }
        const double error = std::abs(lp_yes - r) / r;
        if (error <= 1e-6) {
          ++agree;
          worst_lp = std::max(worst_lp, error);
          continue;
        }
        ++oracle_limited;
        if (lp_yes > r) {
          EXPECT_GT(lp_no, r * (1 + 1e-6));
          EXPECT_GT(test_support::lp_force_closure_margin_exact(grasp_map(curve, q, lp_no)), 0.0)
              << "r " << r << " LP " << lp_yes;
        } else {
          EXPECT_LE(test_support::lp_force_closure_margin_exact(grasp_map(curve, q, lp_yes)), 0.0)
              << "r " << r << " LP " << lp_yes;
        }
      }
    }
  }
  std::printf(
      "%d grasps: %d finite mu* (%d of them 0), %d never force-closure; the LP bisection "
      "within %.2e of %d, off by its own limits on %d; the exact bisection within %.2e; "
      "%d above 1\n",
      grasps, finite, frictionless, never, worst_lp, agree, oracle_limited, worst_exact, above_one);
  EXPECT_GE(grasps, 1000);
  EXPECT_GT(finite, 800);
  EXPECT_GT(above_one, 100);
  EXPECT_LE(oracle_limited, grasps / 10);
}

// Two contacts on a circle of radius R at angles θ and θ + Δ (0 < Δ ≤ π). Both normals
// point at the centre, and the chord between the contacts makes the base angle
// (π − Δ) / 2 of the isosceles triangle (centre, p_1, p_2) with each of them. Two contacts
// are force-closure iff the chord lies strictly inside both friction cones (Nguyen), so
//   μ* = tan((π − Δ) / 2) = cot(Δ / 2),
// and the same with 2π − Δ for Δ > π.
TEST(MuCritical, TwoContactsOnACircleNeedTheCotangentOfHalfTheirSeparation) {
  const auto circle = make_circle(2.0);
  for (const double theta : {0.0, 0.4, 2.5}) {
    for (const double delta : {0.3, kPi / 3, kPi / 2, 2 * kPi / 3, 0.9 * kPi, 1.3 * kPi}) {
      SCOPED_TRACE(delta);
      const std::vector<double> q{theta, theta + delta};
      const double d = delta <= kPi ? delta : kTwoPi - delta;
      const double expected = 1.0 / std::tan(d / 2);
      EXPECT_NEAR(mu_critical(*circle, q), expected, 1e-9 * expected);
    }
  }
}

// Two contacts on the ellipse (a cos u, b sin u) at u and u + π: the chord through the
// centre has direction p(u) = (a cos u, b sin u), the normal at p(u) is along the gradient
// (cos u / a, sin u / b) ∝ (b cos u, a sin u), so the angle φ between them has
//   tan φ = |p × n| / (p · n) = |(a² − b²) sin u cos u| / (a b),
// the same at both ends by symmetry: μ* = (a² − b²) |sin u cos u| / (a b).
TEST(MuCritical, SymmetricContactsOnAnEllipse) {
  const double a = 4.0, b = 2.5;
  const auto ellipse = make_ellipse(a, b);
  for (const double u : {0.1, 0.5, 0.7853981633974483, 1.2, 2.0, 2.9}) {
    SCOPED_TRACE(u);
    const std::vector<double> q{u, u + kPi};
    const double expected = (a * a - b * b) * std::abs(std::sin(u) * std::cos(u)) / (a * b);
    EXPECT_NEAR(mu_critical(*ellipse, q), expected, 1e-9 * expected);
  }
  // On the axes the contacts are antipodal: μ* is rounding (cos π/2 ≠ 0 in double).
  for (const double u : {0.0, kPi / 2}) {
    const std::vector<double> q{u, u + kPi};
    EXPECT_LT(mu_critical(*ellipse, q), 1e-12);
  }
}

// Three fingers 120° apart on a disk: the normals balance any force with no moment, and
// any μ > 0 gives moments of both signs (Σ_i w_i^± = [0; ±3 μ R]), so μ* = 0; in double the
// contacts are off by rounding, and μ* is of that order. Frictionless force closure needs
// four contacts: on the ellipse at ±u and π ± u the four normal wrenches are
// [n_1; τ], [−n_1; τ], [n_2; −τ], [−n_2; −τ], which positively span R³, and μ* = 0 exactly.
TEST(MuCritical, ZeroWhenFrictionIsNotNeeded) {
  const auto circle = make_circle(1.0);
  const std::vector<double> three{0.3, 0.3 + kTwoPi / 3, 0.3 + 2 * kTwoPi / 3};
  const double r3 = mu_critical(*circle, three);
  EXPECT_LT(r3, 1e-12);
  EXPECT_TRUE(exact_fc(*circle, three, 1e-9));
  const auto ellipse = make_ellipse(4, 2.5);
  const std::vector<double> four{0.3, kPi + 0.3, -0.3, kPi - 0.3};
  EXPECT_TRUE(exact_fc(*ellipse, four, 0.0));
  EXPECT_EQ(mu_critical(*ellipse, four), 0.0);
}

// Exactly antipodal contacts (1, 0) and (−1, 0) given as points: not force-closure at μ = 0
// (the wrenches are ±(1, 0, 0)), force-closure at every μ > 0, down to the least positive
// double (f± = (∓1, ±μ) and the moments ±μ are exact, and so is the test): μ* = 0, found by
// the bisection. At (±0.001, 0) the moments 0.001 μ underflow below μ ≈ 1e-321, where W(μ)
// loses its moments: μ* is then a subnormal.
TEST(MuCritical, ExactlyAntipodalContactsNeedNoFriction) {
  const std::vector<Vec2> p{{1, 0}, {-1, 0}}, t{{0, 1}, {0, -1}}, n{{-1, 0}, {1, 0}};
  EXPECT_EQ(mu_critical(p, t, n), 0.0);
  std::vector<Wrench> w;
  for (std::size_t i = 0; i < 2; ++i) {
    const EdgeWrenches e =
        edge_wrenches(p[i], t[i], n[i], std::numeric_limits<double>::denorm_min());
    w.push_back(e.plus);
    w.push_back(e.minus);
  }
  EXPECT_TRUE(force_closure(w));
  const std::vector<Vec2> small{{1e-3, 0}, {-1e-3, 0}};
  const double r = mu_critical(small, t, n);
  EXPECT_GT(r, 0.0);
  EXPECT_LT(r, 1e-300);
}

// A grasp force-closure at the least positive μ has μ* = 0, as the bisection of the bit
// pattern from 0 finds it (every μ it tries force-closure, so its lower end stays 0): the
// same 0, checked against that bisection written out here, on grasps of 3–5 contacts on the
// circle (whose μ* is 0 in exact geometry and 0 or rounding in double) and on the exactly
// antipodal pair.
TEST(MuCritical, ForceClosureAtTheLeastPositiveMuIsZeroAsTheBisectionFindsIt) {
  const auto circle = make_circle(1.5);
  const auto bit_bisection = [](const std::function<bool(double)>& fc) {
    double below = 0.0, above = 1e-3;  // every grasp below is force-closure at 1e-3
    for (;;) {
      const auto lo = std::bit_cast<std::uint64_t>(below);
      const auto hi = std::bit_cast<std::uint64_t>(above);
      if (hi - lo <= 1) return below;
      const double mid = std::bit_cast<double>(lo + (hi - lo) / 2);
      (fc(mid) ? above : below) = mid;
    }
  };
  constexpr double kTiny = std::numeric_limits<double>::denorm_min();
  test_support::Rng rng(20261225);
  int grasps = 0, zero = 0;
  for (int k = 0; k < 600; ++k) {
    const int n = 3 + k % 3;
    const std::vector<double> q = test_support::random_contacts(rng, n, 0.3);
    if (!exact_fc(*circle, q, 1e-3)) continue;
    SCOPED_TRACE("grasp " + std::to_string(k));
    ++grasps;
    const double r = mu_critical(*circle, q);
    const double reference = bit_bisection([&](double mu) { return exact_fc(*circle, q, mu); });
    if (reference == 0.0) {
      EXPECT_EQ(r, 0.0);
      ++zero;
    } else {
      EXPECT_NEAR(r, reference, 1e-9 * reference);
    }
    EXPECT_EQ(r == 0.0, exact_fc(*circle, q, kTiny) || exact_fc(*circle, q, 0.0));
  }
  std::printf("circle: %d grasps force-closure at 1e-3, %d of them with mu* = 0\n", grasps, zero);
  EXPECT_GT(zero, 30);
  const std::vector<Vec2> p{{1, 0}, {-1, 0}}, t{{0, 1}, {0, -1}}, n{{-1, 0}, {1, 0}};
  EXPECT_EQ(mu_critical(p, t, n), 0.0);
}

// The bound: +∞ above it, the same μ* below it; fewer than two contacts are never
// force-closure; two contacts 0.001 apart would need μ ≈ 2000 on the circle.
TEST(MuCritical, InfinityBeyondTheBound) {
  const auto circle = make_circle(1.0);
  EXPECT_EQ(mu_critical(*circle, std::vector<double>{}), kInf);
  EXPECT_EQ(mu_critical(*circle, std::vector<double>{1.0}), kInf);
  const std::vector<double> close{1.0, 1.001};
  const double expected = 1.0 / std::tan(0.0005);
  EXPECT_NEAR(mu_critical(*circle, close), expected, 1e-9 * expected);
  EXPECT_EQ(mu_critical(*circle, close, 1000.0), kInf);
  const std::vector<double> q{0.0, 2.0};
  const double r = mu_critical(*circle, q);
  EXPECT_EQ(mu_critical(*circle, q, 1.0), r);
  EXPECT_EQ(mu_critical(*circle, q, r * 0.999), kInf);
  EXPECT_EQ(mu_critical(*circle, std::vector<double>{0.0, 1e-6}), kInf);
}

// The point overload is the curve overload's arithmetic: the same result, bit for bit.
TEST(MuCritical, PointsAndCurveAgree) {
  const auto ellipse = make_ellipse(4, 2.5);
  test_support::Rng rng(3);
  for (int k = 0; k < 50; ++k) {
    const std::vector<double> q = test_support::random_contacts(rng, 2 + k % 3, 0.05);
    std::vector<Vec2> p, t, n;
    for (const double u : q) {
      p.push_back(ellipse->point(u));
      t.push_back(ellipse->tangent(u));
      n.push_back(ellipse->inward_normal(u));
    }
    EXPECT_EQ(mu_critical(p, t, n), mu_critical(*ellipse, q));
  }
}

TEST(MuCritical, RefusesBadInput) {
  const auto circle = make_circle(1.0);
  const double nan = std::nan("");
  EXPECT_THROW(mu_critical(*circle, std::vector<double>{0.0, nan}), std::invalid_argument);
  EXPECT_THROW(mu_critical(*circle, std::vector<double>{0.0, kInf}), std::invalid_argument);
  const std::vector<double> q{0.0, 2.0};
  for (const double bad : {0.0, -1.0, nan, kInf})
    EXPECT_THROW(mu_critical(*circle, q, bad), std::invalid_argument);
  const std::vector<Vec2> p{{1, 0}, {-1, 0}}, t{{0, 1}, {0, -1}}, n{{-1, 0}, {1, 0}};
  const std::vector<Vec2> short_n{{-1, 0}};
  EXPECT_THROW(mu_critical(p, t, short_n), std::invalid_argument);
  std::vector<Vec2> bad_p = p;
  bad_p[1].y() = nan;
  EXPECT_THROW(mu_critical(bad_p, t, n), std::invalid_argument);
}

// The cost per call on the ellipse (4, 2.5), printed (Release figures in friction_margin.h).
TEST(MuCritical, CostPerCall) {
  const auto ellipse = make_ellipse(4, 2.5);
  for (int n = 2; n <= 4; ++n) {
    test_support::Rng rng(100 + static_cast<std::uint64_t>(n));
    std::vector<std::vector<double>> grasps;
    for (int k = 0; k < 1000; ++k) grasps.push_back(test_support::random_contacts(rng, n, 0.05));
    double sink = 0.0;
    const auto start = std::chrono::steady_clock::now();
    constexpr int kRepeats = 5;
    for (int repeat = 0; repeat < kRepeats; ++repeat)
      for (const auto& q : grasps) sink += std::min(mu_critical(*ellipse, q), 1e5);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("mu_critical, %d contacts: %.2f us per call (checksum %.6g)\n", n,
                1e6 * seconds / (kRepeats * grasps.size()), sink);
    EXPECT_GT(sink, 0.0);
  }
}

}  // namespace
}  // namespace fingergait
