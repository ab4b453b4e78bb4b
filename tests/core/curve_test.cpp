// Tests the curve module: closed forms of the ellipse, circle and superellipse, arc length
// and its inverse, the periodic point spline, and the SPEC and points-file parsers.
#include "fingergait/core/curve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/types.h"

namespace fingergait {
namespace {

// Parameters spread over a few turns in both directions, including the axes.
std::vector<double> sample_parameters() {
  std::vector<double> us;
  for (int i = -40; i <= 120; ++i) us.push_back(0.137 * i);
  for (int k = 0; k < 4; ++k) us.push_back(0.5 * kPi * k);
  us.push_back(kTwoPi);
  us.push_back(-kTwoPi);
  us.push_back(1e3 + 0.25);
  return us;
}

// The message of the InputError that f throws; fails the test if f throws nothing.
std::string input_error_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<Vec2> circle_points(int n, double r) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double t = kTwoPi * i / n;
    points.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return points;
}

// A scratch directory for points files, emptied at the start of each test using it.
std::filesystem::path scratch_directory() {
  const auto dir = std::filesystem::temp_directory_path() / "fingergait_curve_test";
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write_file(const std::string& name, const std::string& content) {
  const auto path = scratch_directory() / name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path.string();
}

// ∫ |p'| by the composite trapezoid rule, spectrally accurate for a smooth periodic
// integrand over whole turns: an independent check of the adaptive quadrature.
double trapezoid_perimeter(const Curve& curve, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += curve.speed(kTwoPi * i / n);
  return sum * kTwoPi / n;
}

TEST(Ellipse, PointTangentNormalCurvatureMatchClosedForms) {
  const double a = 4.0;
  const double b = 2.5;
  const auto curve = make_ellipse(a, b);
  for (const double u : sample_parameters()) {
    const double c = std::cos(u);
    const double s = std::sin(u);
    EXPECT_NEAR(curve->point(u).x(), a * c, 1e-14);
    EXPECT_NEAR(curve->point(u).y(), b * s, 1e-14);
    const double speed = std::sqrt(a * a * s * s + b * b * c * c);
    const Vec2 t = curve->tangent(u);
    EXPECT_NEAR(t.x(), -a * s / speed, 1e-14);
    EXPECT_NEAR(t.y(), b * c / speed, 1e-14);
    const Vec2 n = curve->inward_normal(u);
    EXPECT_NEAR(n.x(), -b * c / speed, 1e-14);
    EXPECT_NEAR(n.y(), -a * s / speed, 1e-14);
    EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    EXPECT_NEAR(t.dot(n), 0.0, 1e-15);
    const double kappa = a * b / std::pow(a * a * s * s + b * b * c * c, 1.5);
    EXPECT_NEAR(curve->curvature(u), kappa, 1e-14 * kappa);
    EXPECT_NEAR(curve->speed(u), speed, 1e-14);
  }
}

TEST(Curve, JetIsPointAndDerivativesBitForBit) {
  // jet(u) shares the costly terms; its values must be those of point, d1 and d2 exactly,
  // so that callers using either give the same bytes.
  const std::vector<std::shared_ptr<const Curve>> curves = {
      make_ellipse(4, 2.5),         make_circle(1.5),
      make_superellipse(3, 2.2, 4), make_superellipse(2.7, 1.9, 3.3),
      make_superellipse(3, 2, 2),   make_point_spline(circle_points(9, 2.0), "nine")};
  for (const auto& curve : curves) {
    for (const double u : sample_parameters()) {
      const CurveJet j = curve->jet(u);
      EXPECT_EQ(j.p, curve->point(u)) << curve->spec() << " u = " << u;
      EXPECT_EQ(j.d1, curve->d1(u)) << curve->spec() << " u = " << u;
      EXPECT_EQ(j.d2, curve->d2(u)) << curve->spec() << " u = " << u;
    }
  }
}

TEST(Curve, InwardNormalPointsInside) {
  const auto spline = make_point_spline(circle_points(32, 2.0), "circle32");
  const std::vector<std::shared_ptr<const Curve>> curves = {
      make_ellipse(4.0, 2.5), make_circle(1.5), make_superellipse(3.0, 1.0, 4.0), spline};
  for (const auto& curve : curves) {
    SCOPED_TRACE(curve->spec());
    for (const double u : sample_parameters()) {
      // A point a little way along n is strictly inside: it lies left of every sampled
      // tangent line (a convex body is the intersection of its tangent half-planes).
      const Vec2 inside = curve->point(u) + 1e-3 * curve->inward_normal(u);
      for (int k = 0; k < 256; ++k) {
        const double v = kTwoPi * k / 256;
        EXPECT_GT(cross2(curve->tangent(v), inside - curve->point(v)), 0.0);
      }
    }
  }
}

TEST(Ellipse, PerimeterMatchesCompleteEllipticIntegral) {
  const std::vector<std::pair<double, double>> axes = {{4.0, 2.5}, {1.0, 1.0},   {3.0, 0.1},
                                                       {0.5, 2.0}, {100.0, 1.0}, {1.0, 1e-3}};
  for (const auto& [a, b] : axes) {
    const double major = std::max(a, b);
    const double minor = std::min(a, b);
    const double e = std::sqrt(1.0 - minor * minor / (major * major));
    const double expected = 4.0 * major * std::comp_ellint_2(e);
    const auto curve = make_ellipse(a, b);
    EXPECT_NEAR(curve->perimeter(), expected, 1e-12 * expected) << curve->spec();
    EXPECT_NEAR(curve->arc_length(0.0, kTwoPi), expected, 1e-12 * expected);
    EXPECT_NEAR(curve->arc_length(-1.3, -1.3 + kTwoPi), expected, 1e-12 * expected);
  }
}

TEST(Ellipse, QuarterArcLengthMatchesIncompleteEllipticIntegral) {
  // The arc between consecutive axis points is a quarter of the perimeter, a E(e).
  const double a = 4.0;
  const double b = 2.5;
  const auto curve = make_ellipse(a, b);
  const double quarter = a * std::comp_ellint_2(std::sqrt(1.0 - b * b / (a * a)));
  for (int k = 0; k < 8; ++k) {
    const double u0 = 0.5 * kPi * k;
    EXPECT_NEAR(curve->arc_length(u0, u0 + 0.5 * kPi), quarter, 1e-13 * quarter);
  }
}

TEST(Curve, ArcLengthIsAdditiveAndCountsWholeTurns) {
  const std::vector<std::shared_ptr<const Curve>> curves = {
      make_ellipse(4.0, 2.5), make_superellipse(2.0, 1.0, 4.0), make_superellipse(1.0, 1.5, 2.5),
      make_point_spline(circle_points(16, 1.0), "c16")};
  for (const auto& curve : curves) {
    SCOPED_TRACE(curve->spec());
    const double p = curve->perimeter();
    EXPECT_NEAR(p, trapezoid_perimeter(*curve, 1 << 16), 1e-9 * p);
    for (const double u0 : {-7.0, -0.3, 0.0, 1.0, 5.9}) {
      for (const double du : {0.0, 0.01, 1.0, 3.0, 6.0}) {
        const double a01 = curve->arc_length(u0, u0 + du);
        const double a12 = curve->arc_length(u0 + du, u0 + du + 2.5);
        EXPECT_NEAR(a01 + a12, curve->arc_length(u0, u0 + du + 2.5), 1e-13 * p);
        EXPECT_NEAR(curve->arc_length(u0, u0 + 3 * kTwoPi + du), 3 * p + a01, 1e-13 * p);
        EXPECT_NEAR(curve->arc_length(u0 + du, u0), -a01, 1e-15 * p);
      }
    }
  }
}

TEST(Curve, ParameterAtArcLengthInvertsArcLength) {
  const std::vector<std::shared_ptr<const Curve>> curves = {
      make_ellipse(4.0, 2.5), make_ellipse(3.0, 0.1), make_superellipse(2.0, 1.0, 6.0),
      make_point_spline(circle_points(12, 1.0), "c12")};
  for (const auto& curve : curves) {
    SCOPED_TRACE(curve->spec());
    const double p = curve->perimeter();
    for (const double u0 : {-2.0, 0.0, 0.7, 4.0, 100.0}) {
      for (const double fraction : {0.0, 1e-9, 0.013, 0.25, 0.5, 0.999, 1.0, 2.37, 5.0}) {
        for (const double sign : {1.0, -1.0}) {
          const double s = sign * fraction * p;
          const double u = curve->parameter_at_arc_length(u0, s);
          EXPECT_TRUE(sign > 0 ? u >= u0 : u <= u0);
          EXPECT_NEAR(curve->arc_length(u0, u), s, 1e-13 * p) << "u0 " << u0 << " s " << s;
        }
      }
    }
  }
  // On a circle the inverse is known: u = u0 + s / r.
  const auto circle = make_circle(2.0);
  for (const double s : {0.0, 0.5, 3.0, 12.0, 40.0, -5.0}) {
    EXPECT_NEAR(circle->parameter_at_arc_length(1.0, s), 1.0 + s / 2.0,
                1e-13 * (1 + std::abs(s) / 2));
  }
}

TEST(Circle, CurvatureRadiusAndLength) {
  const auto circle = make_circle(2.5);
  EXPECT_EQ(circle->spec(), "circle:2.5");
  for (const double u : sample_parameters()) {
    EXPECT_NEAR(circle->curvature(u), 1.0 / 2.5, 1e-15);
    EXPECT_NEAR(circle->point(u).norm(), 2.5, 1e-15);
  }
  EXPECT_NEAR(circle->perimeter(), kTwoPi * 2.5, 1e-14);
  EXPECT_NEAR(circle->arc_length(0.3, 1.3), 2.5, 1e-14);
  EXPECT_NEAR(circle->max_radius(), 2.5, 1e-15);
}

TEST(Curve, MaxRadius) {
  EXPECT_DOUBLE_EQ(make_ellipse(4.0, 2.5)->max_radius(), 4.0);
  EXPECT_DOUBLE_EQ(make_ellipse(1.0, 3.0)->max_radius(), 3.0);
  // The unit superellipse with p = 4 is farthest on its diagonals, where
  // 2 (r/√2)^4 = 1: r = 2^(1/4).
  EXPECT_NEAR(make_superellipse(1.0, 1.0, 4.0)->max_radius(), std::pow(2.0, 0.25), 1e-14);
}

TEST(Superellipse, ExponentTwoIsTheEllipse) {
  const double a = 4.0;
  const double b = 2.5;
  const auto ellipse = make_ellipse(a, b);
  const auto super = make_superellipse(a, b, 2.0);
  EXPECT_NEAR(super->perimeter(), ellipse->perimeter(), 1e-12 * ellipse->perimeter());
  EXPECT_NEAR(super->max_radius(), ellipse->max_radius(), 1e-14);
  for (const double u : sample_parameters()) {
    // The ellipse parameter of the same point, and the closed forms there.
    const Vec2 p = super->point(u);
    EXPECT_NEAR(std::pow(p.x() / a, 2) + std::pow(p.y() / b, 2), 1.0, 1e-14);
    const double t = std::atan2(p.y() / b, p.x() / a);
    EXPECT_NEAR((p - ellipse->point(t)).norm(), 0.0, 1e-14);
    EXPECT_NEAR(super->curvature(u), ellipse->curvature(t), 1e-13 * ellipse->curvature(t));
    EXPECT_NEAR((super->tangent(u) - ellipse->tangent(t)).norm(), 0.0, 1e-14);
    EXPECT_NEAR((super->inward_normal(u) - ellipse->inward_normal(t)).norm(), 0.0, 1e-14);
  }
}

TEST(Superellipse, PointsLieOnTheCurveAndDerivativesMatchDifferences) {
  for (const double exponent : {2.5, 4.0, 7.3, 20.0}) {
    const double a = 3.0;
    const double b = 1.2;
    const auto curve = make_superellipse(a, b, exponent);
    SCOPED_TRACE(curve->spec());
    for (const double u : sample_parameters()) {
      const Vec2 p = curve->point(u);
      EXPECT_NEAR(std::pow(std::abs(p.x() / a), exponent) + std::pow(std::abs(p.y() / b), exponent),
                  1.0, 1e-13);
      EXPECT_NEAR(std::atan2(p.y(), p.x()), std::remainder(u, kTwoPi), 1e-13);
      // κ vanishes to all orders at the axes for large P; rounding may leave it a hair
      // below zero there.
      EXPECT_GE(curve->curvature(u), -1e-14);
      // Central differences, O(h²) accurate, h chosen against rounding.
      const double h = 1e-5;
      const Vec2 d1 = (curve->point(u + h) - curve->point(u - h)) / (2 * h);
      const Vec2 d2 = (curve->d1(u + h) - curve->d1(u - h)) / (2 * h);
      EXPECT_NEAR((curve->d1(u) - d1).norm(), 0.0, 1e-6 * (1 + curve->d1(u).norm()));
      if (exponent == 2.5 && std::abs(std::sin(2 * u)) < 1e-2) continue;  // p'' is only
      // Hölder continuous at the axes for p < 3; differences converge slowly there.
      EXPECT_NEAR((curve->d2(u) - d2).norm(), 0.0, 1e-5 * (1 + curve->d2(u).norm()));
    }
  }
}

TEST(Superellipse, PerimeterMatchesReference) {
  // References: 30-digit mpmath quadrature of sqrt(r² + r'²) over the quadrants.
  struct Case {
    double a, b, p, perimeter;
  };
  const std::vector<Case> cases = {{1.0, 1.0, 4.0, 7.0176979435640416471},
                                   {3.0, 1.2, 2.5, 14.236717341315479564},
                                   {3.0, 1.2, 7.3, 15.771013528901129817},
                                   {2.0, 1.0, 6.0, 11.062549486365046898}};
  for (const Case& c : cases) {
    const auto curve = make_superellipse(c.a, c.b, c.p);
    EXPECT_NEAR(curve->perimeter(), c.perimeter, 1e-13 * c.perimeter) << curve->spec();
  }
}

TEST(Superellipse, ExponentBelowTwoRefused) {
  const std::string message = input_error_message([] { make_superellipse(1.0, 1.0, 1.5); });
  EXPECT_TRUE(contains(message, "superellipse exponent P must be ≥ 2")) << message;
  EXPECT_TRUE(contains(message, "'superellipse:1,1,1.5'")) << message;
}

TEST(PointSpline, ThroughCirclePointsApproximatesTheCircle) {
  const auto curve = make_point_spline(circle_points(64, 1.0), "circle64");
  EXPECT_EQ(curve->spec(), "points:circle64");
  // Uniform points give uniform knots u_i = 2π i / 64, through the points exactly.
  for (int i = 0; i < 64; ++i) {
    const double t = kTwoPi * i / 64;
    EXPECT_NEAR((curve->point(t) - Vec2(std::cos(t), std::sin(t))).norm(), 0.0, 1e-14);
  }
  for (int k = 0; k < 4096; ++k) {
    const double u = kTwoPi * k / 4096;
    EXPECT_NEAR(curve->point(u).norm(), 1.0, 1e-5);
    EXPECT_NEAR((curve->point(u) - Vec2(std::cos(u), std::sin(u))).norm(), 0.0, 1e-5);
    EXPECT_NEAR(curve->curvature(u), 1.0, 0.01);
  }
  EXPECT_NEAR(curve->perimeter(), kTwoPi, 1e-5);
  EXPECT_NEAR(curve->max_radius(), 1.0, 1e-5);
}

TEST(PointSpline, PeriodicAndTwiceContinuouslyDifferentiable) {
  std::vector<Vec2> points;
  for (int i = 0; i < 9; ++i) {
    const double t = kTwoPi * i / 9 + 0.1 * std::sin(3.0 * i);
    points.emplace_back(3.0 * std::cos(t), 1.5 * std::sin(t));
  }
  const auto curve = make_point_spline(points, "ellipse9");
  for (const double u : sample_parameters()) {
    for (const double turns : {-3.0, -1.0, 1.0, 2.0}) {
      const double v = u + turns * kTwoPi;
      EXPECT_NEAR((curve->point(u) - curve->point(v)).norm(), 0.0, 1e-12);
      EXPECT_NEAR((curve->d1(u) - curve->d1(v)).norm(), 0.0, 1e-11);
      EXPECT_NEAR((curve->d2(u) - curve->d2(v)).norm(), 0.0, 1e-10);
    }
  }
  // The knots are at the cumulative chord lengths scaled to 2π, and the spline passes
  // through the points there with p, p', p'' continuous (the wrap at u = 0 included).
  std::vector<double> knots = {0.0};
  double total = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    total += (points[(i + 1) % points.size()] - points[i]).norm();
    knots.push_back(total);
  }
  const double h = 1e-9;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double knot = kTwoPi * knots[i] / total;
    EXPECT_NEAR((curve->point(knot) - points[i]).norm(), 0.0, 1e-14);
    EXPECT_NEAR((curve->point(knot - h) - curve->point(knot + h)).norm(), 0.0, 1e-7);
    EXPECT_NEAR((curve->d1(knot - h) - curve->d1(knot + h)).norm(), 0.0, 1e-7);
    EXPECT_NEAR((curve->d2(knot - h) - curve->d2(knot + h)).norm(), 0.0, 1e-6);
  }
}

TEST(PointSpline, NonConvexPointSetsRefused) {
  // A polygon with a reflex vertex.
  const std::vector<Vec2> dent = {{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}};
  EXPECT_TRUE(contains(input_error_message([&] { make_point_spline(dent, "dent"); }),
                       "object 'points:dent' point 4: the points do not form a convex polygon"));
  // Three collinear points.
  const std::vector<Vec2> flat = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_THROW(make_point_spline(flat, "flat"), InputError);
  // A pentagram: every turn is to the left but the boundary winds twice.
  std::vector<Vec2> star;
  for (int i = 0; i < 5; ++i) {
    const double t = 2.0 * kTwoPi * i / 5;
    star.emplace_back(std::cos(t), std::sin(t));
  }
  const std::string star_message = input_error_message([&] { make_point_spline(star, "star"); });
  EXPECT_TRUE(contains(star_message, "wind around 2 times")) << star_message;
  // A convex polygon whose interpolating spline is not convex: a square with its side
  // midpoints pushed out a little, so that the spline overshoots at the corners.
  const std::vector<Vec2> square = {{0, 0}, {0.5, -0.01}, {1, 0}, {1.01, 0.5},
                                    {1, 1}, {0.5, 1.01},  {0, 1}, {-0.01, 0.5}};
  const std::string square_message =
      input_error_message([&] { make_point_spline(square, "square"); });
  EXPECT_TRUE(contains(square_message, "the spline from this point to the next is not convex"))
      << square_message;
}

TEST(PointSpline, ClockwiseRefused) {
  std::vector<Vec2> points = circle_points(8, 1.0);
  std::reverse(points.begin(), points.end());
  const std::string message = input_error_message([&] { make_point_spline(points, "cw"); });
  EXPECT_TRUE(contains(message, "counter-clockwise")) << message;
  EXPECT_TRUE(contains(message, "points:cw")) << message;
}

TEST(PointSpline, DegenerateInputRefused) {
  EXPECT_TRUE(contains(input_error_message([] { make_point_spline(circle_points(3, 1), "t"); }),
                       "at least 4"));
  std::vector<Vec2> repeated = circle_points(6, 1.0);
  repeated.insert(repeated.begin() + 2, repeated[2]);
  EXPECT_TRUE(contains(input_error_message([&] { make_point_spline(repeated, "r"); }),
                       "point 4: repeats point 3"));
  std::vector<Vec2> closed = circle_points(6, 1.0);
  closed.push_back(closed.front());
  EXPECT_TRUE(contains(input_error_message([&] { make_point_spline(closed, "c"); }),
                       "the last point repeats the first"));
  std::vector<Vec2> nan = circle_points(6, 1.0);
  nan[1].x() = std::nan("");
  EXPECT_TRUE(
      contains(input_error_message([&] { make_point_spline(nan, "n"); }), "point 2: non-finite"));
}

TEST(ObjectSpec, ParsesAndPrintsCanonicalSpecs) {
  EXPECT_EQ(make_ellipse(4, 2.5)->spec(), "ellipse:4,2.5");
  EXPECT_EQ(make_superellipse(0.1, 3, 4)->spec(), "superellipse:0.1,3,4");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"ellipse:4,2.5", "ellipse:4,2.5"},
      {"ellipse:4.0,2.50", "ellipse:4,2.5"},
      {"circle:1e1", "circle:10"},
      {"circle:0.1", "circle:0.1"},
      {"superellipse:2,1,4", "superellipse:2,1,4"},
      {"superellipse:2,1,2.000", "superellipse:2,1,2"},
  };
  for (const auto& [text, canonical] : cases) {
    const auto curve = parse_object_spec(text);
    EXPECT_EQ(curve->spec(), canonical);
    EXPECT_EQ(parse_object_spec(curve->spec())->spec(), canonical);
  }
  EXPECT_NEAR(parse_object_spec("ellipse:4,2.5")->perimeter(), make_ellipse(4, 2.5)->perimeter(),
              0.0);
}

TEST(Curve, SameCurveIsTheKindAndTheDefinition) {
  const auto ellipse = parse_object_spec("ellipse:4,2.5");
  EXPECT_EQ(ellipse->definition(), (std::vector<double>{4.0, 2.5}));
  EXPECT_TRUE(same_curve(*ellipse, *ellipse));
  EXPECT_TRUE(same_curve(*ellipse, *parse_object_spec("ellipse:4.0,25e-1")));
  EXPECT_FALSE(same_curve(*ellipse, *make_ellipse(2.5, 4)));
  EXPECT_FALSE(same_curve(*ellipse, *make_superellipse(4, 2.5, 2)));
  // One circle, traced by two kinds' code: two curves.
  EXPECT_FALSE(same_curve(*make_circle(2), *make_ellipse(2, 2)));
  EXPECT_EQ(make_superellipse(2, 1, 4)->definition(), (std::vector<double>{2.0, 1.0, 4.0}));
  // A spline is its points, whatever names them.
  const auto points = circle_points(16, 1.0);
  const auto spline = make_point_spline(points, "a");
  ASSERT_EQ(spline->definition().size(), 32U);
  EXPECT_EQ(spline->definition()[2], points[1].x());
  EXPECT_EQ(spline->definition()[3], points[1].y());
  EXPECT_TRUE(same_curve(*spline, *make_point_spline(points, "b")));
  EXPECT_FALSE(same_curve(*spline, *make_point_spline(circle_points(16, 1.5), "a")));
  EXPECT_FALSE(same_curve(*spline, *make_point_spline(circle_points(17, 1.0), "a")));
}

TEST(ObjectSpec, MalformedSpecsRefusedWithOneLineMessages) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"ellipse:4", "ellipse needs two numbers A,B"},
      {"ellipse:4,2,1", "ellipse needs two numbers A,B"},
      {"ellipse:4,", "B is missing"},
      {"ellipse:4,x", "B = 'x' is not a number"},
      {"ellipse:4,2.5x", "is not a number"},
      {"ellipse: 4,2", "is not a number"},
      {"ellipse:+4,2", "is not a number"},
      {"ellipse:4,inf", "is not finite"},
      {"ellipse:nan,1", "is not finite"},
      {"ellipse:1e999,1", "is not finite"},
      {"ellipse:0,1", "must be > 0"},
      {"ellipse:-4,1", "must be > 0"},
      {"circle:", "R is missing"},
      {"circle:1,2", "circle needs one number R"},
      {"superellipse:1,1", "superellipse needs three numbers A,B,P"},
      {"superellipse:1,1,1.5", "superellipse exponent P must be ≥ 2"},
      {"square:1", "unknown shape 'square'"},
      {"ellipse", "expected KIND:PARAMETERS"},
      {"", "expected KIND:PARAMETERS"},
      {"points:", "points needs a file name"},
  };
  for (const auto& [spec, part] : cases) {
    const std::string message = input_error_message([&] { parse_object_spec(spec); });
    EXPECT_EQ(message.rfind("object '" + spec + "': ", 0), 0u) << message;
    EXPECT_TRUE(contains(message, part)) << message;
    EXPECT_FALSE(contains(message, "\n")) << message;
  }
}

TEST(ObjectSpec, ConstructorsRefuseBadNumbers) {
  EXPECT_THROW(make_ellipse(std::nan(""), 1.0), InputError);
  EXPECT_THROW(make_ellipse(1.0, -1.0), InputError);
  EXPECT_THROW(make_circle(0.0), InputError);
  EXPECT_THROW(make_circle(INFINITY), InputError);
  EXPECT_THROW(make_superellipse(1.0, 1.0, INFINITY), InputError);
  EXPECT_TRUE(contains(input_error_message([] { make_circle(-2.0); }),
                       "object 'circle:-2': R must be finite and > 0"));
}

TEST(Curve, NonFiniteParameterIsABrokenContract) {
  const auto curve = make_ellipse(2.0, 1.0);
  EXPECT_THROW(curve->arc_length(0.0, INFINITY), std::invalid_argument);
  EXPECT_THROW(curve->parameter_at_arc_length(std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(wrap_parameter(INFINITY), std::invalid_argument);
  EXPECT_EQ(wrap_parameter(-1e-300), 0.0);
  EXPECT_NEAR(wrap_parameter(-1.0), kTwoPi - 1.0, 1e-15);
  EXPECT_NEAR(wrap_parameter(7.0), 7.0 - kTwoPi, 1e-15);
}

TEST(PointsFile, ReadsCommentsBlankLinesAndCrLf) {
  std::string text = "# a circle of radius 2\n\n";
  for (const Vec2& p : circle_points(24, 2.0)) {
    text += std::to_string(p.x()) + "\t " + std::to_string(p.y()) + "  # point\r\n";
  }
  const std::string path = write_file("good.txt", text);
  const auto curve = read_point_spline(path);
  EXPECT_EQ(curve->spec(), "points:" + path);
  EXPECT_NEAR(curve->max_radius(), 2.0, 1e-3);
  const auto parsed = parse_object_spec("points:" + path);
  EXPECT_EQ(parsed->spec(), "points:" + path);
  EXPECT_NEAR(parsed->perimeter(), curve->perimeter(), 0.0);
}

TEST(PointsFile, ErrorsNameTheFileAndTheLine) {
  std::string good;
  for (const Vec2& p : circle_points(6, 1.0)) {
    good += std::to_string(p.x()) + " " + std::to_string(p.y()) + "\n";
  }
  struct Case {
    std::string name;
    std::string content;
    std::string part;  // expected after "points file '<path>'"
  };
  const std::vector<Case> cases = {
      {"empty.txt", "", ": no points"},
      {"comments.txt", "# nothing\n\n   \n", ": no points"},
      {"three.txt", "1 0\n0 1\n-1 0\n", ": 3 points; at least 4 are needed"},
      {"three_numbers.txt", "# header\n1 0\n0 1 2\n-1 0\n0 -1\n",
       " line 3: expected two numbers 'x y'"},
      {"one_number.txt", "1 0\n0\n-1 0\n0 -1\n", " line 2: expected two numbers 'x y'"},
      {"junk.txt", "1 0\n0 1x\n-1 0\n0 -1\n", " line 2: expected two numbers 'x y'"},
      {"word.txt", "1 0\n0 1\nminus 0\n0 -1\n", " line 3: expected two numbers 'x y'"},
      {"nan.txt", "1 0\n0 1\n-1 nan\n0 -1\n", " line 3: non-finite number 'nan'"},
      {"inf.txt", "inf 0\n0 1\n-1 0\n0 -1\n", " line 1: non-finite number 'inf'"},
      {"huge.txt", "1 0\n0 1e999\n-1 0\n0 -1\n", " line 2: number '1e999' is out of range"},
      {"binary.txt",
       good + std::string("\x7f"
                          "ELF\x02\x01\x00\x00",
                          8),
       " line 7: not a text file (control byte 0x7f)"},
      {"nul.txt", std::string("1 0\n0 1\0\n", 9), " line 2: not a text file (control byte 0x00)"},
      {"repeat.txt", "1 0\n0 1\n\n0 1\n-1 0\n0 -1\n", " line 4: repeats the point on line 2"},
      {"clockwise.txt", "1 0\n0 -1\n-1 0\n0 1\n",
       ": the points run clockwise; they must be counter-clockwise"},
      {"dent.txt", "0 0\n2 0\n2 2\n1 0.5\n0 2\n", " line 4: the points do not form a convex"},
  };
  for (const Case& c : cases) {
    const std::string path = write_file(c.name, c.content);
    const std::string message = input_error_message([&] { read_point_spline(path); });
    EXPECT_TRUE(contains(message, "points file '" + path + "'" + c.part)) << message;
    EXPECT_FALSE(contains(message, "\n")) << message;
  }
  const std::string missing = (scratch_directory() / "missing.txt").string();
  std::filesystem::remove(missing);
  EXPECT_TRUE(contains(input_error_message([&] { read_point_spline(missing); }),
                       "points file '" + missing + "': cannot be opened"));
  const std::string directory = scratch_directory().string();
  EXPECT_TRUE(contains(input_error_message([&] { read_point_spline(directory); }),
                       "points file '" + directory + "': is a directory"));
  EXPECT_TRUE(contains(input_error_message([&] { parse_object_spec("points:" + missing); }),
                       "points file '" + missing + "'"));
}

}  // namespace
}  // namespace fingergait
