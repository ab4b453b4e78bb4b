// Tests core/src/exact_sign.cpp: the filtered orient3d against exact rational arithmetic.
#include "fingergait/core/exact_sign.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "exact_sign_testing.h"  // core/src: the exact path's counter
#include "support/exact_oracle.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

using test_support::exact_tsp_sign;
using test_support::Rng;
using test_support::uniform01;

Vec3 random_vec(Rng& rng, double scale) {
  return Vec3(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1) * scale;
}

TEST(ExactSign, GenericInputsAgreeWithRationals) {
  Rng rng(1);
  for (int k = 0; k < 20000; ++k) {
    const Vec3 a = random_vec(rng, 1), b = random_vec(rng, 3), c = random_vec(rng, 0.5);
    ASSERT_EQ(orient3d(a, b, c), exact_tsp_sign(a, b, c));
    ASSERT_EQ(orient3d_exact(a, b, c), exact_tsp_sign(a, b, c));
  }
}

TEST(ExactSign, ExactlyCoplanarIsZeroAndOneUlpDecides) {
  Rng rng(2);
  for (int k = 0; k < 5000; ++k) {
    // Dyadic a, b and c = 3a − 5b: every sum is exact, so det[a b c] = 0 exactly.
    const Vec3 a = (random_vec(rng, 1024).array().round() / 1024).matrix();
    const Vec3 b = (random_vec(rng, 1024).array().round() / 1024).matrix();
    const Vec3 c = 3 * a - 5 * b;
    ASSERT_EQ(orient3d(a, b, c), 0);
    for (int axis = 0; axis < 3; ++axis) {
      for (const double dir : {-1.0, 1.0}) {
        Vec3 d = c;
        d[axis] = std::nextafter(d[axis], dir * std::numeric_limits<double>::infinity());
        ASSERT_EQ(orient3d(a, b, d), exact_tsp_sign(a, b, d)) << "axis " << axis;
      }
    }
  }
}

TEST(ExactSign, NearlyCoplanarRealValues) {
  // c = a + b rounded: the determinant is a few ulps of rounding away from zero.
  Rng rng(3);
  int nonzero = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 a = random_vec(rng, 1), b = random_vec(rng, 1);
    const Vec3 c = 0.37 * a + 1.91 * b;
    const int s = orient3d(a, b, c);
    ASSERT_EQ(s, exact_tsp_sign(a, b, c));
    nonzero += s != 0;
  }
  EXPECT_GT(nonzero, 1000);  // the rounding really leaves nonzero determinants to decide
}

TEST(ExactSign, ExtremeMagnitudes) {
  Rng rng(4);
  const double scales[] = {1e-310, 1e-200, 1e-30, 1.0, 1e30, 1e200, 1e300};
  for (int k = 0; k < 5000; ++k) {
    const Vec3 a = random_vec(rng, scales[k % 7]);
    const Vec3 b = random_vec(rng, scales[(k / 7) % 7]);
    Vec3 c = random_vec(rng, scales[(k / 49) % 7]);
    if (k % 3 == 0) c = a;  // exactly dependent
    ASSERT_EQ(orient3d(a, b, c), exact_tsp_sign(a, b, c)) << k;
  }
  // Products that underflow in double must not fool the filter.
  const Vec3 a(0x1p600, 0, 0), b(0, 0x1p-600, 1), c(0, 1, 0x1p-600);
  EXPECT_EQ(orient3d(a, b, c), exact_tsp_sign(a, b, c));
  EXPECT_EQ(orient3d(a, b, c), -1);
}

// The exact path's expansions (entries 0 or 2^−300 … 2^300): components of very different
// magnitudes in one vector, exactly and nearly dependent vectors, against the rationals.
TEST(ExactSign, ExpansionsAgreeWithRationalsAcrossTheirRange) {
  Rng rng(7);
  const double scales[] = {0x1p-299, 0x1p-150, 0x1p-40, 1.0, 0x1p40, 0x1p150, 0x1p299};
  const auto spread = [&](int k) {
    Vec3 v;
    for (int i = 0; i < 3; ++i)
      v[i] =
          (2 * uniform01(rng) - 1) * scales[(k + 3 * i + static_cast<int>(7 * uniform01(rng))) % 7];
    return v;
  };
  int zeros = 0;
  for (int k = 0; k < 30000; ++k) {
    const Vec3 a = spread(k), b = spread(k + 1);
    Vec3 c = spread(k + 2);
    if (k % 3 == 0) c = a;                                    // exactly dependent
    if (k % 3 == 1) c = Vec3(a.x(), a.y(), a.z()) * 0.5 + b;  // dependent to rounding
    if (k % 5 == 0) c[k % 3] = 0.0;
    ASSERT_EQ(orient3d_exact(a, b, c), exact_tsp_sign(a, b, c)) << k;
    zeros += exact_tsp_sign(a, b, c) == 0;
  }
  EXPECT_GT(zeros, 1000);
}

// Beyond the expansions' range (exact_sign.cpp: orient3d_scaled): entries from subnormals to
// 2^1000 in one vector, the disk's tiny torques, exactly and nearly dependent vectors, and
// determinants whose large terms cancel exactly so that terms a thousand bits below decide.
TEST(ExactSign, ScaledTermsAgreeWithRationalsBeyondTheRange) {
  Rng rng(8);
  const double scales[] = {0x1p-1070, 0x1p-1030, 0x1p-700, 0x1p-400, 0x1p-160,
                           1.0,       0x1p160,   0x1p400,  0x1p700,  0x1p1000};
  const auto spread = [&](int k) {
    Vec3 v;
    for (int i = 0; i < 3; ++i)
      v[i] = (2 * uniform01(rng) - 1) *
             scales[(k + 3 * i + static_cast<int>(10 * uniform01(rng))) % 10];
    return v;
  };
  int zeros = 0, negative = 0, positive = 0;
  for (int k = 0; k < 30000; ++k) {
    const Vec3 a = spread(k), b = spread(k + 1);
    Vec3 c = spread(k + 2);
    if (k % 4 == 0) c = a;            // exactly dependent
    if (k % 4 == 1) c = 0.5 * a + b;  // dependent to rounding
    if (k % 7 == 0) c[k % 3] = 0.0;
    const int s = exact_tsp_sign(a, b, c);
    ASSERT_EQ(orient3d_exact(a, b, c), s) << k;
    ASSERT_EQ(orient3d(a, b, c), s) << k;
    zeros += s == 0;
    negative += s < 0;
    positive += s > 0;
  }
  EXPECT_GT(zeros, 1000);
  EXPECT_GT(negative, 5000);
  EXPECT_GT(positive, 5000);
  // a and b alike but for tiny z: the terms of magnitude 1 cancel exactly and
  // det = (b_z − a_z)(c_x − c_y), a thousand bits below them, decides.
  for (const double t : {0x1p-1074, 1e-320, 1e-310, 4.2e-163, 1e-30}) {
    for (const double d : {-1.0, 1.0}) {
      const Vec3 a(1, 1, t), b(1, 1, 3 * t), c(1.5 + d, 1.5, 1);
      ASSERT_EQ(orient3d_exact(a, b, c), exact_tsp_sign(a, b, c)) << t;
      EXPECT_EQ(orient3d(a, b, c), d > 0 ? 1 : -1) << t;
    }
    const Vec3 a(1, 1, t), b(1, 1, 3 * t), c(0.7, 0.7, 1);  // c_x = c_y: exactly zero
    EXPECT_EQ(orient3d(a, b, c), 0) << t;
  }
  // Rows the planner met on a disk (its contacts' torques are rounding residues).
  const Vec3 a(-1, 1.45589e-299, 2.91178e-299), b(0.608761, 0.793353, 0), c(0.793353, -0.608761, 0);
  EXPECT_EQ(orient3d(a, b, c), exact_tsp_sign(a, b, c));
  const Vec3 d(-1, 7.83657e-317, 1.56731e-316), e(-1, -7.83657e-317, -1.56731e-316),
      f(-0.793353, 0.608761, 0);
  EXPECT_EQ(orient3d(d, e, f), exact_tsp_sign(d, e, f));
}

// Below the range the filter takes underflow's absolute error into account
// (exact_sign.cpp: sign_past_filter): wrenches A ± μB at μ = 1e-160, as
// core/friction_margin.h's bisection forms them, down to subnormal μ, are decided without
// the exact path, and agree with the rationals.
TEST(ExactSign, FilterBelowTheRangeDecidesTinyFrictionWrenches) {
  Rng rng(9);
  for (const double mu : {1e-160, 1e-250, 1e-310}) {
    const std::uint64_t before = test_hooks::exact_fallback_count();
    int calls = 0;
    for (int k = 0; k < 2000; ++k) {
      std::array<Vec3, 3> w;
      for (Vec3& v : w) {
        const double u = 6.283185307179586 * uniform01(rng);
        const Vec3 a(-std::cos(u), -std::sin(u), 0.0), b(-std::sin(u), std::cos(u), 2.0);
        v = a + (uniform01(rng) < 0.5 ? mu : -mu) * b;
      }
      ASSERT_EQ(orient3d(w[0], w[1], w[2]), exact_tsp_sign(w[0], w[1], w[2])) << mu << " " << k;
      ++calls;
    }
    const std::uint64_t exact = test_hooks::exact_fallback_count() - before;
    EXPECT_LT(exact, static_cast<std::uint64_t>(calls / 10)) << mu;
  }
}

TEST(ExactSign, FilterDecidesEasyCases) {
  Rng rng(5);
  const std::uint64_t before = test_hooks::exact_fallback_count();
  for (int k = 0; k < 1000; ++k)
    orient3d(random_vec(rng, 1), random_vec(rng, 1), random_vec(rng, 1));
  EXPECT_LT(test_hooks::exact_fallback_count() - before, 5u);
}

TEST(ExactSign, SplitCrossProductMatches) {
  Rng rng(6);
  for (int k = 0; k < 10000; ++k) {
    const Vec3 a = random_vec(rng, 1), b = random_vec(rng, 1);
    const Vec3 c = k % 2 ? random_vec(rng, 1) : Vec3(2 * a - b);
    const CrossWithBound ab = cross_with_bound(a, b);
    ASSERT_EQ(tsp_sign(ab, a, b, c), exact_tsp_sign(a, b, c));
  }
}

}  // namespace
}  // namespace fingergait
