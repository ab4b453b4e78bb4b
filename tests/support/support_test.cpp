// Tests the reference oracles (LP, qhull, exact Definition 3.1) and the random generators.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/exact_oracle.h"
#include "support/lp_force_closure.h"
#include "support/qhull_force_closure.h"
#include "support/random_grasps.h"
#include "support/self_overlap.h"

namespace fingergait::test_support {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

struct Verdicts {
  bool lp;
  bool qhull;
  bool exact;
};

Verdicts all_verdicts(const std::vector<Wrench>& w) {
  return {lp_force_closure(w), qhull_force_closure(w), exact_force_closure(w)};
}

void expect_all(const std::vector<Wrench>& w, bool expected) {
  const Verdicts v = all_verdicts(w);
  EXPECT_EQ(v.lp, expected) << "LP";
  EXPECT_EQ(v.qhull, expected) << "qhull";
  EXPECT_EQ(v.exact, expected) << "exact";
}

const std::vector<Wrench> kAxes = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
const std::vector<Wrench> kTetrahedron = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};

TEST(Oracles, SignedAxesAreForceClosure) { expect_all(kAxes, true); }

TEST(Oracles, RegularTetrahedronIsForceClosure) { expect_all(kTetrahedron, true); }

TEST(Oracles, VerdictIsScaleFree) {
  for (const double s : {1e-30, 1e-8, 1e8, 1e30}) {
    std::vector<Wrench> w = kTetrahedron;
    for (Wrench& wi : w) wi *= s;
    expect_all(w, true);
    w.pop_back();
    expect_all(w, false);
  }
}

TEST(Oracles, PositiveRescalingOfSingleWrenchesKeepsVerdict) {
  std::vector<Wrench> w = kAxes;
  w[0] *= 1e6;
  w[3] *= 1e-6;
  expect_all(w, true);
}

TEST(Oracles, TooFewOrDegenerateSetsAreNotForceClosure) {
  expect_all({}, false);
  expect_all({{1, 2, 3}}, false);
  expect_all({{1, 0, 0}, {0, 1, 0}, {-1, -1, -1}}, false);
  expect_all({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, false);
  expect_all({{1, 2, 3}, {-1, -2, -3}, {2, 4, 6}, {-3, -6, -9}}, false);
}

TEST(Oracles, ZeroWrenchesDoNotChangeTheVerdict) {
  std::vector<Wrench> w = kTetrahedron;
  w.emplace_back(0, 0, 0);
  expect_all(w, true);
  w.erase(w.begin());
  expect_all(w, false);
}

TEST(Oracles, PlanarSetsAreNotForceClosure) {
  // The plane z = 0, positively spanned, and a tilted plane.
  expect_all({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {1, 1, 0}}, false);
  expect_all({{1, 0, 1}, {0, 1, 1}, {-1, -1, -2}, {2, -1, 1}, {-1, 2, 1}}, false);
  Rng rng(11);
  for (int trial = 0; trial < 500; ++trial) {
    const Wrench a(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
    const Wrench b(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
    std::vector<Wrench> w;
    for (int k = 0; k < 8; ++k) {
      w.push_back((uniform_int(rng, -4, 4) * a + uniform_int(rng, -4, 4) * b).eval());
    }
    // Not exactly planar in double: only the exact oracle sees rank ≤ 2 exactly; the
    // floating-point oracles must still reject a set this flat.
    EXPECT_FALSE(lp_force_closure(w));
    EXPECT_FALSE(qhull_force_closure(w));
  }
}

TEST(Oracles, SetsInAHalfSpaceAreNotForceClosure) {
  Rng rng(12);
  for (int trial = 0; trial < 2000; ++trial) {
    const Wrench h(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
    std::vector<Wrench> w;
    const int m = uniform_int(rng, 4, 16);
    while (static_cast<int>(w.size()) < m) {
      const Wrench x(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
      if (x.dot(h) > 1e-3) w.push_back(x);
    }
    expect_all(w, false);
  }
}

TEST(Oracles, BoundarySetsAreNotForceClosure) {
  Rng rng(13);
  for (int trial = 0; trial < 2000; ++trial) {
    expect_all(random_boundary_wrenches(rng, uniform_int(rng, 4, 12)), false);
  }
}

TEST(Oracles, NonFiniteInputIsRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Wrench> w = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, nan}};
  EXPECT_THROW(lp_force_closure(w), std::invalid_argument);
  EXPECT_THROW(qhull_force_closure(w), std::invalid_argument);
  EXPECT_THROW(exact_force_closure(w), std::invalid_argument);
}

// The rational simplex: the signed axes have the margin 1/6 (c_i = 1/6 each), and without
// −e3 the set is on the boundary, t* = 0 exactly.
TEST(Oracles, ExactMarginLpByHand) {
  EXPECT_EQ(lp_force_closure_margin_exact(kAxes), 1.0 / 6.0);
  const std::vector<Wrench> boundary(kAxes.begin(), kAxes.end() - 1);
  EXPECT_EQ(lp_force_closure_margin_exact(boundary), 0.0);
  EXPECT_EQ(lp_force_closure_margin_exact(std::vector<Wrench>{{1, 0, 0}, {0, 1, 0}}), -1.0);
}

// The grip LP on a disk of radius R held at (R, 0) and (−R, 0) with friction μ: contact 1
// has f± = (−1, ±μ) with moments ±μ R, contact 2 f± = (1, ∓μ) with moments ±μ R. A weight
// (0, −W) needs friction W from the two, at most μ per unit of normal force each:
// z* = W / (2μ). A push (1, 0) is held by contact 1's normal force 1; contact 1 alone
// cannot hold (−1, 0).
TEST(Oracles, GripLpByHand) {
  const double mu = 0.25, r = 2.0, weight = 3.0;
  const std::vector<Wrench> w{
      {-1, mu, mu * r}, {-1, -mu, -mu * r}, {1, -mu, mu * r}, {1, mu, -mu * r}};
  EXPECT_NEAR(lp_grip_force(w, Wrench(0, -weight, 0)), weight / (2 * mu), 1e-12);
  EXPECT_NEAR(lp_grip_force(w, Wrench(1, 0, 0)), 1.0, 1e-12);
  EXPECT_EQ(lp_grip_force(std::span<const Wrench>(w).first(2), Wrench(-1, 0, 0)),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(lp_grip_force(w, Wrench::Zero()), 0.0);
  EXPECT_THROW(lp_grip_force(std::span<const Wrench>(w).first(3), Wrench::Zero()),
               std::invalid_argument);
}

TEST(ExactTsp, KnownSigns) {
  const Vec3 e1(1, 0, 0), e2(0, 1, 0), e3(0, 0, 1);
  EXPECT_EQ(exact_tsp_sign(e1, e2, e3), 1);
  EXPECT_EQ(exact_tsp_sign(e2, e1, e3), -1);
  EXPECT_EQ(exact_tsp_sign(e1, e2, e1 + e2), 0);
  // Far below the floating-point resolution of the other terms.
  EXPECT_EQ(exact_tsp_sign(e1, e2, Vec3(1, 1, 1e-300)), 1);
  EXPECT_EQ(exact_tsp_sign(e1, e2, Vec3(1, 1, -4.9e-324)), -1);
  // A determinant whose double evaluation cancels to 0: 2^-60 survives exactly.
  const double d = std::ldexp(1.0, -60);
  EXPECT_EQ(exact_tsp_sign(Vec3(1, 1, 0), Vec3(1, 1 + std::ldexp(1.0, -52), 0), Vec3(d, d, 1)), 1);
  EXPECT_EQ(exact_tsp_sign(Vec3(1, 1 + d, 0), Vec3(1, 1, 0), e3), 0);  // 1 + 2^-60 == 1
}

TEST(ExactTsp, AgreesWithDoubleDeterminantAwayFromZero) {
  Rng rng(14);
  for (int trial = 0; trial < 20000; ++trial) {
    Eigen::Matrix3d m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = uniform01(rng) - 0.5;
    const double det = m.determinant();
    if (std::abs(det) < 1e-9) continue;
    EXPECT_EQ(exact_tsp_sign(m.col(0), m.col(1), m.col(2)), det > 0 ? 1 : -1);
  }
}

// 20 000 generic grasps of the ellipse (4, 2.5), μ = 0.3, with 3 to 8 contacts (6 to 16
// edge wrenches): the three oracles agree on every one.
TEST(Oracles, AgreeOnRandomEllipseGrasps) {
  Rng rng(2024);
  const std::array<double, 1> mus = {0.3};
  int fc = 0;
  int disagreements = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const RandomGrasp g = random_grasp(rng, uniform_int(rng, 3, 8), 0.01, mus);
    const std::vector<Wrench> w = ellipse_grasp_map(4.0, 2.5, g.mu, g.q);
    const Verdicts v = all_verdicts(w);
    if (v.lp != v.exact || v.qhull != v.exact) {
      if (++disagreements <= 5) {
        ADD_FAILURE() << "trial " << trial << ": LP " << v.lp << " qhull " << v.qhull << " exact "
                      << v.exact << " margin " << lp_force_closure_margin(w);
      }
    }
    fc += v.exact ? 1 : 0;
  }
  EXPECT_EQ(disagreements, 0);
  // Both verdicts are well represented.
  EXPECT_GT(fc, 2000);
  EXPECT_LT(fc, 18000);
}

// Small-integer sets are degenerate (zero vectors, parallel pairs, exact zero TSPs) but
// well conditioned: the LP is reliable there, and so is qhull.
TEST(Oracles, AgreeOnSmallIntegerSets) {
  Rng rng(7);
  int fc = 0;
  int disagreements = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::vector<Wrench> w = random_integer_wrenches(rng, uniform_int(rng, 3, 12));
    const Verdicts v = all_verdicts(w);
    if (v.lp != v.exact || v.qhull != v.exact) {
      if (++disagreements <= 5) {
        ADD_FAILURE() << "trial " << trial << ": LP " << v.lp << " qhull " << v.qhull << " exact "
                      << v.exact;
      }
    }
    fc += v.exact ? 1 : 0;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(fc, 1000);
  EXPECT_LT(fc, 19000);
}

TEST(Oracles, AgreeOnSetsWithAnExactlyCoplanarTriple) {
  Rng rng(8);
  int fc = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const std::vector<Wrench> w = random_coplanar_wrenches(rng, uniform_int(rng, 4, 12));
    const Verdicts v = all_verdicts(w);
    EXPECT_EQ(v.lp, v.exact) << "trial " << trial;
    EXPECT_EQ(v.qhull, v.exact) << "trial " << trial;
    fc += v.exact ? 1 : 0;
  }
  EXPECT_GT(fc, 100);
  EXPECT_LT(fc, 4900);
}

TEST(RandomGrasps, ContactsAreSeparatedInRangeAndDeterministic) {
  Rng rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = uniform_int(rng, 1, 10);
    const double sep = 0.5 * uniform01(rng);
    const std::vector<double> q = random_contacts(rng, n, sep);
    ASSERT_EQ(q.size(), static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < q.size(); ++i) {
      EXPECT_GE(q[i], 0.0);
      EXPECT_LT(q[i], kTwoPi);
      for (std::size_t j = i + 1; j < q.size(); ++j) {
        const double d = std::abs(q[i] - q[j]);
        EXPECT_GE(std::min(d, kTwoPi - d), sep - 1e-12);
      }
    }
  }
  Rng a(99), b(99);
  EXPECT_EQ(random_contacts(a, 6, 0.2), random_contacts(b, 6, 0.2));
  EXPECT_THROW(random_contacts(a, 7, 1.0), std::invalid_argument);
}

TEST(RandomGrasps, MuComesFromTheList) {
  Rng rng(4);
  const std::array<double, 3> mus = {0.1, 0.3, 0.5};
  std::array<int, 3> seen{};
  for (int trial = 0; trial < 300; ++trial) {
    const double mu = random_mu(rng, mus);
    for (std::size_t k = 0; k < mus.size(); ++k) seen[k] += mu == mus[k] ? 1 : 0;
  }
  EXPECT_EQ(seen[0] + seen[1] + seen[2], 300);
  for (const int s : seen) EXPECT_GT(s, 50);
}

TEST(RandomGrasps, IntegerWrenchesStayInTheBox) {
  Rng rng(5);
  int zeros = 0;
  for (const Wrench& w : random_integer_wrenches(rng, 1000)) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(w(k), std::round(w(k)));
      EXPECT_GE(w(k), -2.0);
      EXPECT_LE(w(k), 2.0);
      zeros += w(k) == 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(zeros, 300);
}

TEST(RandomGrasps, GeneratedSetsLieExactlyOnAnFcSurface) {
  Rng rng(6);
  for (int trial = 0; trial < 500; ++trial) {
    for (const std::vector<Wrench>& w :
         {random_boundary_wrenches(rng, 6), random_coplanar_wrenches(rng, 6)}) {
      bool zero_tsp = false;
      for (std::size_t i = 0; i < w.size() && !zero_tsp; ++i) {
        for (std::size_t j = i + 1; j < w.size() && !zero_tsp; ++j) {
          for (std::size_t k = j + 1; k < w.size() && !zero_tsp; ++k) {
            zero_tsp = !w[i].cross(w[j]).isZero(0.0) && !w[k].isZero(0.0) &&
                       exact_tsp_sign(w[i], w[j], w[k]) == 0;
          }
        }
      }
      EXPECT_TRUE(zero_tsp);
    }
  }
}

TEST(RandomGrasps, EllipseEdgeWrenchesMatchTheDefinition) {
  // At u = 0: p = (4, 0), t = (0, 1), n = (−1, 0); f± = (−1, ±μ), τ± = 4 · (±μ).
  const std::array<double, 1> q = {0.0};
  const std::vector<Wrench> w = ellipse_grasp_map(4.0, 2.5, 0.3, q);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR((w[0] - Wrench(-1, 0.3, 1.2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((w[1] - Wrench(-1, -0.3, -1.2)).norm(), 0.0, 1e-15);
  // An antipodal pair on the major axis with friction is force-closure (Nguyen).
  const std::array<double, 2> antipodal = {0.0, kTwoPi / 2};
  expect_all(ellipse_grasp_map(4.0, 2.5, 0.3, antipodal), true);
  const std::array<double, 2> near = {0.0, 0.3};
  expect_all(ellipse_grasp_map(4.0, 2.5, 0.3, near), false);
}

// The self-overlap test (self_overlap.h) on the paper's finger (links 3, 3, 1.5, r = 0.7,
// width 0.3, base at the origin along x): straight and bent postures are clear; link 3
// folded back onto link 2 puts the tip on link 2 (its centre 1.5 sin 20° = 0.51 from the
// axis of link 2, within r + w/2); an elbow folded shut with link 3 turned back along link
// 1 puts link 3 and the tip on link 1 (and folds both joints past 150°).
TEST(SelfOverlap, FoldedFingersOverlapAndOpenOnesDoNot) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const RawFinger f{{0.0, 0.0, 0.0}, {3.0, 3.0, 1.5}, 0.3, 0.7};
  EXPECT_TRUE(self_overlaps(f, {0.0, 0.0, 0.0}).empty());
  EXPECT_TRUE(self_overlaps(f, {0.3, 1.2, 1.0}).empty());
  EXPECT_TRUE(self_overlaps(f, {0.0, 0.0, 140.0 * kDeg}).empty());  // 1.5 sin 40° = 0.96
  EXPECT_EQ(self_overlaps(f, {0.0, 0.0, 160.0 * kDeg}),
            (std::vector<std::string>{"tip/link 2", "link 2/link 3"}));
  const std::vector<std::string> shut = self_overlaps(f, {0.0, 175.0 * kDeg, -175.0 * kDeg});
  EXPECT_NE(std::find(shut.begin(), shut.end(), "tip/link 1"), shut.end());
  EXPECT_NE(std::find(shut.begin(), shut.end(), "link 1/link 3"), shut.end());
  // The base pose moves the whole finger: the verdicts do not change.
  const RawFinger g{{5.0, -2.0, 1.1}, {3.0, 3.0, 1.5}, 0.3, 0.7};
  EXPECT_EQ(self_overlaps(g, {0.0, 0.0, 160.0 * kDeg}),
            (std::vector<std::string>{"tip/link 2", "link 2/link 3"}));
  EXPECT_TRUE(self_overlaps(g, {0.0, 0.0, 140.0 * kDeg}).empty());
  // Adjacent links: clear up to a bend of 150° either way, overlapping beyond their knuckle
  // past it (link 3 of 1.5 is longer than the knuckle, 0.56).
  for (const double deg : {-150.0 + 1e-7, 149.9999999}) {
    EXPECT_TRUE(self_overlaps(g, {0.0, deg * kDeg, 0.0}).empty()) << deg;
  }
  EXPECT_EQ(self_overlaps(g, {0.0, 150.001 * kDeg, 0.0}),
            std::vector<std::string>{"link 1/link 2"});
  EXPECT_EQ(self_overlaps(g, {0.0, -150.001 * kDeg, 0.0}),
            std::vector<std::string>{"link 1/link 2"});
  EXPECT_EQ(self_overlaps(g, {0.0, 0.0, -151.0 * kDeg}),
            (std::vector<std::string>{"tip/link 2", "link 2/link 3"}));  // 1.5 sin 29° = 0.73
}

}  // namespace
}  // namespace fingergait::test_support
