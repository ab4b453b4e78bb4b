// Tests core/src/point_spline.cpp beyond curve_test.cpp: the periodic spline through n equally
// spaced points of a circle against its closed form (the cyclic system's solution
// M_i = λ P_i, the tangent at the knots, the midpoints' radius), the defining equations of the
// second derivatives on uneven knots, invariance under similarities, and the refusals
// curve_test.cpp does not reach, with their messages.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/core/pose.h"
#include "fingergait/core/types.h"

namespace fingergait {
namespace {

Vec2 unit(double a) { return Vec2(std::cos(a), std::sin(a)); }

template <class F>
std::string input_error_message(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

// P_i = r e(α + iθ), θ = 2π/n: equal chords, so knots t_i = i h with h = θ. The periodic
// system h M_{i−1} + 4h M_i + h M_{i+1} = (6/h)(P_{i+1} − 2 P_i + P_{i−1}) is solved by
// M_i = λ P_i, since P_{i+1} + P_{i−1} = 2 cos θ P_i:
//   λ = 6 (cos θ − 1) / (h² (cos θ + 2)).
// The cubic's tangent at t_i is then 3 r sin θ / (h (2 + cos θ)) along e(α + iθ + π/2), and its
// midpoint (P_i + P_{i+1})/2 − h² (M_i + M_{i+1})/16 lies at radius
// r cos(θ/2) (1 − λ h²/8) on the bisector.
TEST(PointSpline, EquallySpacedCirclePointsClosedForm) {
  for (const int n : {4, 7, 30}) {
    const double r = 2.0, alpha = 0.3, theta = kTwoPi / n, h = theta;
    std::vector<Vec2> points;
    for (int i = 0; i < n; ++i) points.push_back(r * unit(alpha + i * theta));
    const auto spline = make_point_spline(points, "circle");
    const double lambda = 6.0 * (std::cos(theta) - 1.0) / (h * h * (std::cos(theta) + 2.0));
    const double speed = 3.0 * r * std::sin(theta) / (h * (2.0 + std::cos(theta)));
    const double mid_radius = r * std::cos(theta / 2.0) * (1.0 - lambda * h * h / 8.0);
    for (int i = 0; i < n; ++i) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", i = " + std::to_string(i));
      const double t = i * h, a = alpha + i * theta;
      EXPECT_NEAR((spline->point(t) - points[i]).norm(), 0.0, 1e-14);
      EXPECT_NEAR((spline->d2(t) - lambda * points[i]).norm(), 0.0, 1e-12 * std::abs(lambda) * r);
      EXPECT_NEAR((spline->d1(t) - speed * unit(a + kPi / 2.0)).norm(), 0.0, 1e-13 * speed);
      EXPECT_NEAR((spline->point(t + h / 2.0) - mid_radius * unit(a + theta / 2.0)).norm(), 0.0,
                  1e-14);
    }
    // The midpoints fall inside the circle by O(h⁴): for n = 30, by about 2e-5 · r.
    if (n == 30) {
      EXPECT_LT(r - mid_radius, 1e-4);
      EXPECT_GT(r - mid_radius, 0.0);
    }
  }
}

// Uneven points: the knots are 2π times the cumulative chord fractions, and the second
// derivatives at them satisfy the periodic C² equations
//   h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1}
//     = 6 ((P_{i+1} − P_i)/h_i − (P_i − P_{i−1})/h_{i−1}).
TEST(PointSpline, SecondDerivativesSolveThePeriodicSystemOnUnevenKnots) {
  std::vector<Vec2> points;
  for (int i = 0; i < 11; ++i) {
    const double t = kTwoPi * i / 11 + 0.15 * std::sin(2.0 * i);
    points.emplace_back(3.0 * std::cos(t) + 0.2, 1.2 * std::sin(t) - 0.4);
  }
  const auto spline = make_point_spline(points, "uneven");
  const std::size_t n = points.size();
  std::vector<double> knots{0.0};
  for (std::size_t i = 0; i < n; ++i)
    knots.push_back(knots.back() + (points[(i + 1) % n] - points[i]).norm());
  const double total = knots.back();
  for (double& k : knots) k *= kTwoPi / total;
  std::vector<Vec2> M;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR((spline->point(knots[i]) - points[i]).norm(), 0.0, 1e-14);
    M.push_back(spline->d2(knots[i]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
    const double h0 = knots[i] - (i == 0 ? knots[n - 1] - kTwoPi : knots[i - 1]);
    const double h1 = knots[i + 1] - knots[i];
    const Vec2 lhs = h0 * M[prev] + 2.0 * (h0 + h1) * M[i] + h1 * M[next];
    const Vec2 rhs = 6.0 * ((points[next] - points[i]) / h1 - (points[i] - points[prev]) / h0);
    EXPECT_NEAR((lhs - rhs).norm(), 0.0, 1e-12 * rhs.norm()) << "i = " << i;
  }
}

// Scaling, turning and moving the points by a similarity scales every chord alike, so the
// knots stay and the spline is the same similarity of the first: p̃ = s R p + d, p̃' = s R p',
// p̃'' = s R p''.
TEST(PointSpline, SimilarityOfThePointsIsTheSimilarityOfTheSpline) {
  std::vector<Vec2> points, moved;
  const double s = 2.5, turn = 0.8;
  const Vec2 d(-4.0, 1.5);
  for (int i = 0; i < 9; ++i) {
    const double t = kTwoPi * i / 9 + 0.1 * std::cos(3.0 * i);
    points.emplace_back(2.0 * std::cos(t), 1.4 * std::sin(t));
    moved.push_back(s * rotate(turn, points.back()) + d);
  }
  const auto a = make_point_spline(points, "a");
  const auto b = make_point_spline(moved, "b");
  for (int k = 0; k < 200; ++k) {
    const double u = 0.0317 * k;
    EXPECT_NEAR((b->point(u) - (s * rotate(turn, a->point(u)) + d)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((b->d1(u) - s * rotate(turn, a->d1(u))).norm(), 0.0, 1e-11);
    EXPECT_NEAR((b->d2(u) - s * rotate(turn, a->d2(u))).norm(), 0.0, 1e-10);
  }
  EXPECT_NEAR(b->perimeter(), s * a->perimeter(), 1e-12 * b->perimeter());
}

TEST(PointSpline, RefusalsWithTheirMessages) {
  // Collinear points that go out and back: no consecutive repeats, no area.
  const std::vector<Vec2> flat{{0, 0}, {1, 0}, {2, 0}, {1, 0}};
  EXPECT_EQ(input_error_message([&] { make_point_spline(flat, "flat"); }),
            "object 'points:flat': the points enclose no area");
  std::vector<Vec2> big{{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  big[1] = Vec2(1e7, 0.5);
  EXPECT_EQ(input_error_message([&] { make_point_spline(big, "big"); }),
            "object 'points:big' point 2: coordinate magnitude above 1e6 is absurd (1e+07, 0.5)");
  // From text, the lines are named; the source is the spec's.
  const auto square = parse_point_spline("# a diamond\n1 0\n0 1\n-1 0\n0 -1\n", "inline");
  EXPECT_EQ(square->spec(), "points:inline");
  EXPECT_EQ(square->definition(), (std::vector<double>{1, 0, 0, 1, -1, 0, 0, -1}));
  EXPECT_EQ(input_error_message([] { parse_point_spline("1 0\n0 1\n-2e6 0\n0 -1\n", "inline"); }),
            "points file 'inline' line 3: coordinate magnitude above 1e6 is absurd (-2e+06, 0)");
  EXPECT_EQ(input_error_message([] { parse_point_spline("1 0\n0 1\n1 0\n0 1\n", "inline"); }),
            "points file 'inline': the points enclose no area");
  // Over 16 MiB of text is not a points file, whatever it holds.
  const std::string huge((std::size_t{16} << 20) + 1, ' ');
  EXPECT_EQ(input_error_message([&] { parse_point_spline(huge, "huge"); }),
            "points file 'huge': larger than 16 MiB; not a points file");
}

}  // namespace
}  // namespace fingergait
