// Tests core/src/fc_surface.cpp: the counting identity of section 4, the base equations
// against the TSPs they stand for, and the disk's analytic FC-surfaces (eq. 6.1–6.3).
#include "fingergait/core/fc_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "fingergait/core/force_closure.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/wrench.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

long binom(int n, int k) {
  if (k < 0 || k > n) return 0;
  long r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

TEST(FcSurface, CountingIdentity) {
  for (int n = 2; n <= 12; ++n) {
    const std::vector<FcSurface> s = fc_surfaces(n);
    long two = 0;
    std::set<std::array<int, 3>> triples;
    for (const FcSurface& f : s) {
      two += f.two_contact();
      triples.insert(f.columns);
    }
    EXPECT_EQ(static_cast<long>(s.size()), binom(2 * n, 3)) << n;
    EXPECT_EQ(4 * binom(n, 2) + 8 * binom(n, 3), binom(2 * n, 3)) << n;
    EXPECT_EQ(two, 4 * binom(n, 2)) << n;
    EXPECT_EQ(static_cast<long>(s.size()) - two, 8 * binom(n, 3)) << n;
    EXPECT_EQ(triples.size(), s.size()) << "every column triple once";
  }
}

TEST(FcSurface, BaseEquationsPerContactSet) {
  // Each pair of contacts: two surfaces of 4.1 and two of 4.2; each triple: one 4.5,
  // three 4.6, three 4.8, one 4.12 (the six equations that must actually be computed).
  const std::vector<FcSurface> s = fc_surfaces(4);
  std::map<std::set<int>, std::map<BaseEquation, int>> count;
  for (const FcSurface& f : s) {
    std::set<int> c{f.contacts[0], f.contacts[1]};
    if (!f.two_contact()) c.insert(f.contacts[2]);
    ++count[c][f.base];
  }
  for (const auto& [contacts, eqs] : count) {
    if (contacts.size() == 2) {
      EXPECT_EQ(eqs.at(BaseEquation::k4_1), 2);
      EXPECT_EQ(eqs.at(BaseEquation::k4_2), 2);
    } else {
      EXPECT_EQ(eqs.at(BaseEquation::k4_5), 1);
      EXPECT_EQ(eqs.at(BaseEquation::k4_6), 3);
      EXPECT_EQ(eqs.at(BaseEquation::k4_8), 3);
      EXPECT_EQ(eqs.at(BaseEquation::k4_12), 1);
    }
  }
  EXPECT_EQ(count.size(), static_cast<std::size_t>(binom(4, 2) + binom(4, 3)));
}

TEST(FcSurface, EvaluateEqualsTheTspOfItsColumns) {
  test_support::Rng rng(21);
  const auto curve = make_ellipse(4, 2.5);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 5;
    const auto q = test_support::random_contacts(rng, n, 0.05);
    const std::vector<Wrench> w = grasp_map(*curve, q, 0.3);
    for (const FcSurface& f : fc_surfaces(n)) {
      const auto [a, b, c] = f.columns;
      const double tsp = w[a].cross(w[b]).dot(w[c]);
      ASSERT_NEAR(evaluate(f, *curve, 0.3, q), tsp, 1e-12 * (1 + std::fabs(tsp)))
          << equation_number(f.base);
    }
  }
}

TEST(FcSurface, EvaluateFromWrenchesIsEvaluateBitForBit) {
  test_support::Rng rng(22);
  const auto curve = make_superellipse(3, 2.2, 4);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 2 + trial % 5;
    const auto q = test_support::random_contacts(rng, n, 0.05);
    std::vector<EdgeWrenches> w;
    for (const double u : q) w.push_back(edge_wrenches(*curve, u, 0.4));
    for (const FcSurface& f : fc_surfaces(n))
      ASSERT_EQ(evaluate(f, w), evaluate(f, *curve, 0.4, q)) << equation_number(f.base);
  }
}

TEST(FcSurface, ForceClosureChangesOnlyAcrossSurfaces) {
  // Along a path in C_3, the verdict may flip only between samples where some FC-surface
  // changes sign.
  const auto curve = make_ellipse(4, 2.5);
  const std::vector<FcSurface> surfaces = fc_surfaces(3);
  auto at = [&](double t) { return std::vector<double>{0.3 + t, 2.1 + 0.5 * t, 4.4 - 0.7 * t}; };
  const int steps = 4000;
  int flips = 0;
  std::vector<double> q0 = at(0.0);
  for (int k = 1; k <= steps; ++k) {
    const std::vector<double> q1 = at(6.0 * k / steps);
    const bool fc0 = force_closure(grasp_map(*curve, q0, 0.3));
    const bool fc1 = force_closure(grasp_map(*curve, q1, 0.3));
    if (fc0 != fc1) {
      ++flips;
      bool crossed = false;
      for (const FcSurface& f : surfaces)
        crossed |= (evaluate(f, *curve, 0.3, q0) > 0) != (evaluate(f, *curve, 0.3, q1) > 0);
      EXPECT_TRUE(crossed) << "step " << k;
    }
    q0 = q1;
  }
  EXPECT_GT(flips, 2);
}

// Example 6.1: on a disk the FC-surfaces of C_2 and C_3 are the planes
//   θ_i − θ_j = 2 tan⁻¹(±1/μ)   (6.1–6.3)
// and the 3-contact surfaces have no zeros away from coincident contacts.
TEST(FcSurface, DiskAnalyticSurfaces) {
  const double r = 1.3;
  const auto disk = make_circle(r);
  for (const double mu : {0.3, 0.7}) {
    const double crit = 2.0 * std::atan(1.0 / mu);
    // 2-contact surfaces: every root in θ2 (θ1 fixed) is at θ2 − θ1 ≡ ±crit.
    for (const FcSurface& f : fc_surfaces(2)) {
      const double t1 = 0.4;
      const int samples = 20000;
      int roots = 0;
      auto g = [&](double t2) { return evaluate(f, *disk, mu, std::vector<double>{t1, t2}); };
      for (int k = 0; k < samples; ++k) {
        double lo = t1 + 1e-6 + (kTwoPi - 2e-6) * k / samples;
        double hi = t1 + 1e-6 + (kTwoPi - 2e-6) * (k + 1) / samples;
        if ((g(lo) > 0) == (g(hi) > 0)) continue;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          ((g(mid) > 0) == (g(lo) > 0) ? lo : hi) = mid;
        }
        const double d = std::remainder(0.5 * (lo + hi) - t1, kTwoPi);
        EXPECT_NEAR(std::fabs(d), crit, 1e-9) << equation_number(f.base);
        ++roots;
      }
      EXPECT_EQ(roots, 1) << equation_number(f.base) << " columns " << f.columns[0] << f.columns[1]
                          << f.columns[2];
    }
    // The boundaries of the FC-sets in C_3 are only these planes: along random lines in
    // C_3, the contact modes change only where some θ_i − θ_j crosses ±crit. (Surfaces
    // 4.6 and 4.8 have zeros in C_3 too, but on the disk they bound no FC-set; 4.5 and
    // 4.12 keep one sign.)
    test_support::Rng rng(22);
    auto modes_at = [&](const std::vector<double>& q) {
      return fc_grasp_id(grasp_map(*disk, q, mu));
    };
    auto side = [&](const std::vector<double>& q, int i, int j) {
      const double d = std::fabs(std::remainder(q[i] - q[j], kTwoPi));
      return d > crit;
    };
    int changes = 0;
    for (int line = 0; line < 40; ++line) {
      const auto q0 = test_support::random_contacts(rng, 3, 0.3);
      const auto dir = test_support::random_contacts(rng, 3, 0.0);
      auto at = [&](double t) {
        return std::vector<double>{q0[0] + t * (dir[0] - 3), q0[1] + t * (dir[1] - 3),
                                   q0[2] + t * (dir[2] - 3)};
      };
      std::vector<double> prev = at(0.0);
      for (int k = 1; k <= 3000; ++k) {
        const std::vector<double> cur = at(k / 3000.0);
        if (modes_at(prev) != modes_at(cur)) {
          ++changes;
          bool crossed = false;
          for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j) crossed |= side(prev, i, j) != side(cur, i, j);
          // Coincident contacts (a diagonal Δ_ij) also end a mode.
          for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j)
              crossed |= std::fabs(std::remainder(cur[i] - cur[j], kTwoPi)) < 0.01;
          EXPECT_TRUE(crossed) << "mode change off the planes 6.1-6.3 at line " << line;
        }
        prev = cur;
      }
    }
    EXPECT_GT(changes, 20);
    for (const FcSurface& f : fc_surfaces(3)) {
      if (f.base != BaseEquation::k4_5 && f.base != BaseEquation::k4_12) continue;
      int pos = 0, neg = 0;
      for (int k = 0; k < 5000; ++k) {
        auto q = test_support::random_contacts(rng, 3, 0.01);
        std::sort(q.begin(), q.end());
        const double v = evaluate(f, *disk, mu, q);
        pos += v > 0;
        neg += v < 0;
      }
      EXPECT_TRUE(pos == 0 || neg == 0) << equation_number(f.base);
    }
  }
}

}  // namespace
}  // namespace fingergait
