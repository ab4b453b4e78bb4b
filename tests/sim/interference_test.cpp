// Tests the interference checker: pieces vs. the true curve, analytic clearances, pairs,
// self-interference, timing.
#include "fingergait/sim/interference.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "fingergait/sim/hand.h"
#include "interference_testing.h"

namespace fingergait::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kBox2d = 1e-5;  // Box2D works in float

Vec2 dir(double a) { return Vec2(std::cos(a), std::sin(a)); }

// The distance from p_O to the curve: 2048 samples, then golden-section refinement.
double distance_to_curve(const Curve& curve, const Vec2& p_O) {
  constexpr int n = 2048;
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const double d2 = (curve.point(kTwoPi * i / n) - p_O).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  double lo = kTwoPi * (best - 1) / n;
  double hi = kTwoPi * (best + 1) / n;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 80; ++it) {
    const double x1 = hi - g * (hi - lo);
    const double x2 = lo + g * (hi - lo);
    if ((curve.point(x1) - p_O).squaredNorm() < (curve.point(x2) - p_O).squaredNorm()) {
      hi = x2;
    } else {
      lo = x1;
    }
  }
  return std::sqrt(std::min(best_d2, (curve.point(0.5 * (lo + hi)) - p_O).squaredNorm()));
}

bool in_polygon(const std::vector<Vec2>& v, const Vec2& p, double eps) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 e = v[(i + 1) % v.size()] - v[i];
    if (cross2(e, p - v[i]) < -eps * e.norm()) return false;
  }
  return true;
}

bool in_union(const std::vector<ConvexPolygon>& pieces, const Vec2& p, double eps) {
  for (const ConvexPolygon& piece : pieces) {
    if (in_polygon(piece.p_BV, p, eps)) return true;
  }
  return false;
}

FingerModel finger(const Pose2& X_WB, std::array<double, 3> links, double width, double r) {
  FingerModel f;
  f.X_WB = X_WB;
  f.links = links;
  f.link_width = width;
  f.tip_radius = r;
  return f;
}

// A model without self-interference: the tests of the pairs between bodies of different
// fingers and the object (the self pairs have their own tests, InterferenceSelf, which turn
// it on; model.h's default).
Model model_of(std::shared_ptr<const Curve> curve, double tol, std::vector<FingerModel> fingers) {
  Model m;
  m.self_interference = false;
  m.curve = std::move(curve);
  m.curve_tolerance = tol;
  m.fingers = std::move(fingers);
  return m;
}

// A straight finger (q = 0) whose tip centre is at c_W and whose links run back from it
// along the direction `away`.
FingerModel straight_finger_to(const Vec2& c_W, double away, std::array<double, 3> links,
                               double width, double r) {
  const double length = links[0] + links[1] + links[2];
  return finger(Pose2{c_W + length * dir(away), away + kPi}, links, width, r);
}

const std::vector<std::array<double, 3>> kStraight3(3, std::array<double, 3>{0.0, 0.0, 0.0});

// The pieces hold every curve sample, are valid Box2D polygons, and their outer boundary
// stays within the tolerance of the curve (measured independently here).
TEST(InterferencePieces, EncloseTheCurveWithinTolerance) {
  struct Case {
    std::shared_ptr<const Curve> curve;
    bool ellipse;
    double a, b;
  };
  const std::vector<Case> cases = {{make_ellipse(4.0, 2.5), true, 4.0, 2.5},
                                   {make_circle(1.5), false, 1.5, 1.5}};
  for (const Case& c : cases) {
    for (const double tol : {1e-2, 1e-3}) {
      const InterferenceChecker checker(model_of(c.curve, tol, {}));
      const auto& pieces = checker.object_pieces();
      SCOPED_TRACE(c.curve->spec() + " tol " + std::to_string(tol));
      std::printf("%s tol %g: outline %zu vertices, %zu pieces (%d caps), deviation %.3e\n",
                  c.curve->spec().c_str(), tol, checker.outline().size(), pieces.size(),
                  checker.boundary_piece_count(), checker.curve_deviation());
      EXPECT_GT(checker.curve_deviation(), 0.0);
      EXPECT_LE(checker.curve_deviation(), tol);
      // Valid for Box2D: 3 to 8 vertices, strictly convex, counter-clockwise.
      for (const ConvexPolygon& piece : pieces) {
        const std::size_t m = piece.p_BV.size();
        ASSERT_GE(m, 3u);
        ASSERT_LE(m, 8u);
        for (std::size_t i = 0; i < m; ++i) {
          const Vec2& p0 = piece.p_BV[i];
          const Vec2& p1 = piece.p_BV[(i + 1) % m];
          const Vec2& p2 = piece.p_BV[(i + 2) % m];
          EXPECT_GT(cross2(p1 - p0, p2 - p1), 0.0);
        }
      }
      // Every dense curve sample is inside or on the union.
      constexpr int n = 20000;
      for (int i = 0; i < n; ++i) {
        const Vec2 p = c.curve->point(kTwoPi * i / n);
        ASSERT_TRUE(in_union(pieces, p, 1e-12)) << "u = " << kTwoPi * i / n;
      }
      // The largest distance to the curve of a boundary point outside the curve.
      double worst = 0.0;
      for (const ConvexPolygon& piece : pieces) {
        for (std::size_t i = 0; i < piece.p_BV.size(); ++i) {
          const Vec2& p0 = piece.p_BV[i];
          const Vec2& p1 = piece.p_BV[(i + 1) % piece.p_BV.size()];
          for (int s = 0; s <= 16; ++s) {
            const Vec2 p = p0 + (s / 16.0) * (p1 - p0);
            const double level = (p.x() / c.a) * (p.x() / c.a) + (p.y() / c.b) * (p.y() / c.b);
            if (level > 1.0) worst = std::max(worst, distance_to_curve(*c.curve, p));
          }
        }
      }
      EXPECT_LE(worst, checker.curve_deviation() + 1e-9);
      EXPECT_GE(worst, 0.99 * checker.curve_deviation());
    }
  }
}

TEST(InterferencePieces, OtherConvexCurvesAndBadTolerances) {
  const auto superellipse = make_superellipse(2.0, 1.0, 4.0);
  const InterferenceChecker checker(model_of(superellipse, 1e-3, {}));
  EXPECT_LE(checker.curve_deviation(), 1e-3);
  for (int i = 0; i < 4000; ++i) {
    EXPECT_TRUE(in_union(checker.object_pieces(), superellipse->point(kTwoPi * i / 4000), 1e-12));
  }
  const auto ellipse = make_ellipse(4.0, 2.5);
  EXPECT_THROW(InterferenceChecker(model_of(ellipse, 0.0, {})), std::invalid_argument);
  EXPECT_THROW(InterferenceChecker(model_of(ellipse, std::nan(""), {})), std::invalid_argument);
  EXPECT_THROW(InterferenceChecker(model_of(ellipse, 1e-12, {})), std::invalid_argument);
  EXPECT_THROW(InterferenceChecker(model_of(nullptr, 1e-3, {})), std::invalid_argument);
}

// A fingertip disk near the ellipse, the links running away from it: the clearance is the
// true distance from the disk to the ellipse, less at most the stated deviation.
TEST(InterferenceClearance, DiskNearEllipseMatchesTrueDistance) {
  const auto ellipse = make_ellipse(4.0, 2.5);
  const Pose2 X_WO{Vec2(1.0, -2.0), 0.7};
  const double r = 0.3;
  for (const double tol : {1e-3, 1e-4}) {
    const Vec2 centres_O[] = {Vec2(4.6, 0.2), Vec2(-3.1, 2.4),  Vec2(0.3, -3.0),
                              Vec2(2.9, 2.2), Vec2(-4.5, -0.4), Vec2(6.0, 4.0)};
    for (const Vec2& c_O : centres_O) {
      const double d_true = distance_to_curve(*ellipse, c_O);
      // The links run back along the direction from the nearest point (outward).
      double away = 0.0;
      {
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 8192; ++i) {
          const Vec2 p = ellipse->point(kTwoPi * i / 8192);
          if ((p - c_O).norm() < best) {
            best = (p - c_O).norm();
            away = std::atan2(c_O.y() - p.y(), c_O.x() - p.x()) + X_WO.theta;
          }
        }
      }
      const Vec2 c_W = transform(X_WO, c_O);
      const InterferenceChecker checker(
          model_of(ellipse, tol, {straight_finger_to(c_W, away, {1.0, 1.0, 1.0}, 0.1, r)}));
      const std::array<double, 3> q{0.0, 0.0, 0.0};
      const ClearanceReport rep = checker.check(X_WO, std::span(&q, 1), std::vector<bool>{false});
      SCOPED_TRACE("centre " + std::to_string(c_O.x()) + ", " + std::to_string(c_O.y()));
      EXPECT_EQ(to_string(rep.closest), "finger 1 tip / object");
      EXPECT_LE(rep.clearance, d_true - r + kBox2d);
      EXPECT_NEAR(rep.clearance, d_true - r, checker.curve_deviation() + kBox2d);
    }
  }
}

// Two straight fingers pointing at each other along x, the object far away.
TEST(InterferenceClearance, FingersFacingEachOther) {
  const double r = 0.5;
  const Model model = model_of(make_ellipse(4.0, 2.5), 1e-3,
                               {finger(Pose2{Vec2(-4.0, 0.0), 0.0}, {1.0, 1.0, 1.0}, 0.2, r),
                                finger(Pose2{Vec2(4.0, 0.0), kPi}, {1.0, 1.0, 1.0}, 0.2, r)});
  const InterferenceChecker checker(model);
  const std::vector<std::array<double, 3>> q(2, {0.0, 0.0, 0.0});
  const ClearanceReport rep = checker.check(Pose2{Vec2(0.0, 100.0), 0.0}, q, {false, false});
  EXPECT_NEAR(rep.clearance, 2.0 - 2 * r, kBox2d);
  EXPECT_EQ(to_string(rep.closest), "finger 1 tip / finger 2 tip");
  // Bent by q_1 = 90°, finger 1 stands along x = −4 from y = 0 to 3: its link 1 (x up to
  // −3.9) is 4.9 − r from finger 2's tip centre (1, 0), nearer than anything else.
  const std::vector<std::array<double, 3>> bent{{kPi / 2, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  const ClearanceReport b = checker.check(Pose2{Vec2(0.0, 100.0), 0.0}, bent, {false, false});
  EXPECT_NEAR(b.clearance, 4.9 - r, kBox2d);
  EXPECT_EQ(to_string(b.closest), "finger 1 link 1 / finger 2 tip");
}

// Two parallel straight fingers one unit apart: the links are the closest bodies.
TEST(InterferenceClearance, ParallelFingersLinkGap) {
  const Model model = model_of(make_circle(1.0), 1e-3,
                               {finger(Pose2{Vec2(0.0, 0.0), 0.0}, {1.0, 1.0, 1.0}, 0.2, 0.05),
                                finger(Pose2{Vec2(0.0, 1.0), 0.0}, {1.0, 1.0, 1.0}, 0.2, 0.05)});
  const InterferenceChecker checker(model);
  const std::vector<std::array<double, 3>> q(2, {0.0, 0.0, 0.0});
  const ClearanceReport rep = checker.check(Pose2{Vec2(0.0, -50.0), 0.0}, q, {false, false});
  EXPECT_NEAR(rep.clearance, 0.8, kBox2d);
  EXPECT_NE(to_string(rep.closest).find("link"), std::string::npos);
  EXPECT_EQ(rep.pairs, 4 + 4 + 16);
}

TEST(InterferenceClearance, OverlapsGiveZero) {
  // Finger 2 crosses finger 1's link 2.
  const Model model =
      model_of(make_ellipse(4.0, 2.5), 1e-3,
               {finger(Pose2{Vec2(0.0, 0.0), 0.0}, {1.0, 1.0, 1.0}, 0.2, 0.3),
                finger(Pose2{Vec2(1.5, -1.0), kPi / 2}, {0.5, 0.5, 2.0}, 0.2, 0.3)});
  for (const bool cull : {true, false}) {
    const InterferenceChecker checker = InterferenceTesting::make(model, cull);
    const std::vector<std::array<double, 3>> q(2, {0.0, 0.0, 0.0});
    const ClearanceReport rep = checker.check(Pose2{Vec2(0.0, 50.0), 0.0}, q, {false, false});
    EXPECT_EQ(rep.clearance, 0.0);
    EXPECT_NE(to_string(rep.closest).find("finger 1"), std::string::npos);
    EXPECT_NE(to_string(rep.closest).find("finger 2"), std::string::npos);
  }
  // The ellipse's boundary crosses finger 1's link 1 (no body centre inside it).
  const Model crossing = model_of(make_ellipse(4.0, 2.5), 1e-3,
                                  {finger(Pose2{Vec2(0.0, 0.0), 0.0}, {1.0, 1.0, 1.0}, 0.2, 0.3)});
  for (const bool cull : {true, false}) {
    const InterferenceChecker checker = InterferenceTesting::make(crossing, cull);
    const std::array<double, 3> q{0.0, 0.0, 0.0};
    const ClearanceReport over =
        checker.check(Pose2{Vec2(0.0, 2.55), 0.0}, std::span(&q, 1), {false});
    EXPECT_EQ(over.clearance, 0.0);
    EXPECT_EQ(to_string(over.closest), "finger 1 link 1 / object");
    EXPECT_GT(over.queries, 0);
  }
  // A finger deep inside the object overlaps it without touching its boundary.
  const Model inside = model_of(make_ellipse(4.0, 2.5), 1e-3,
                                {finger(Pose2{Vec2(-1.0, 0.0), 0.0}, {0.5, 0.5, 0.5}, 0.1, 0.1)});
  for (const bool cull : {true, false}) {
    const InterferenceChecker checker = InterferenceTesting::make(inside, cull);
    const std::array<double, 3> q{0.0, 0.0, 0.0};
    const ClearanceReport rep = checker.check(Pose2{}, std::span(&q, 1), {false});
    EXPECT_EQ(rep.clearance, 0.0);
    EXPECT_EQ(to_string(rep.closest), "finger 1 link 1 / object");
  }
}

// A tip resting on the ellipse: excluded when touching, overlapping the pieces when not.
TEST(InterferenceClearance, TouchingTipIsExcluded) {
  const auto ellipse = make_ellipse(4.0, 2.5);
  const double u = 1.1;
  const double r = 0.7;
  const Vec2 out = -ellipse->inward_normal(u);
  const Vec2 c_O = ellipse->point(u) + r * out;
  const Model model =
      model_of(ellipse, 1e-3,
               {straight_finger_to(c_O, std::atan2(out.y(), out.x()), {1.5, 1.5, 1.0}, 0.2, r)});
  const InterferenceChecker checker(model);
  const std::array<double, 3> q{0.0, 0.0, 0.0};
  const ClearanceReport touching = checker.check(Pose2{}, std::span(&q, 1), {true});
  EXPECT_EQ(to_string(touching.closest), "finger 1 link 3 / object");
  // Link 3 ends at the tip centre, r from the curve along the normal; its corners are
  // farther (the curve lies inside its tangent line).
  EXPECT_LE(touching.clearance, r + kBox2d);
  EXPECT_GE(touching.clearance, r - checker.curve_deviation() - kBox2d);
  EXPECT_EQ(touching.pairs, 3);
  const ClearanceReport free = checker.check(Pose2{}, std::span(&q, 1), {false});
  EXPECT_EQ(free.clearance, 0.0);
  EXPECT_EQ(to_string(free.closest), "finger 1 tip / object");
  EXPECT_EQ(free.pairs, 4);
}

// Three fingers whose tips rest on the ellipse 4 × 2.5 at u = π/2, 7π/6, 11π/6, link 3
// along the inward normal, the elbow chosen for the larger clearance.
struct Grasp {
  Model model;
  std::vector<std::array<double, 3>> q;
};

Grasp three_finger_grasp(double tol) {
  Grasp g;
  const auto ellipse = make_ellipse(4.0, 2.5);
  const double r = 0.7;
  g.model = model_of(ellipse, tol, {});
  std::vector<Vec2> centres;
  std::vector<double> phi3;
  for (const double u : {kPi / 2, 7 * kPi / 6, 11 * kPi / 6}) {
    const Vec2 n_in = ellipse->inward_normal(u);
    const Vec2 c = ellipse->point(u) - r * n_in;
    const Vec2 wrist = c - 1.0 * n_in;
    const Vec2 t = ellipse->tangent(u);
    g.model.fingers.push_back(
        finger(Pose2{wrist - 2.0 * n_in + 1.5 * t, std::atan2(n_in.y(), n_in.x())}, {2.0, 2.0, 1.0},
               0.2, r));
    centres.push_back(c);
    phi3.push_back(std::atan2(n_in.y(), n_in.x()));
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const auto sols = inverse_kinematics(g.model.fingers[i], centres[i], phi3[i]);
    EXPECT_FALSE(sols.empty());
    g.q.push_back(sols.empty() ? std::array<double, 3>{} : sols[0]);
  }
  // The elbow of each finger that keeps it farther from everything.
  for (std::size_t i = 0; i < 3; ++i) {
    const InterferenceChecker checker(g.model);
    double best = -1.0;
    std::array<double, 3> chosen = g.q[i];
    for (const auto& sol : inverse_kinematics(g.model.fingers[i], centres[i], phi3[i])) {
      auto q = g.q;
      q[i] = sol;
      const double c =
          checker.check_finger(static_cast<int>(i), Pose2{}, q, {true, true, true}).clearance;
      if (c > best) {
        best = c;
        chosen = sol;
      }
    }
    g.q[i] = chosen;
  }
  return g;
}

TEST(InterferenceQueries, CountsAndCullingAgreeWithEveryPair) {
  const Grasp g = three_finger_grasp(1e-3);
  const InterferenceChecker culled(g.model);
  const InterferenceChecker every = InterferenceTesting::make(g.model, false);
  const int caps = every.boundary_piece_count();
  const ClearanceReport grasp = culled.check(Pose2{}, g.q, {true, true, true});
  EXPECT_GT(grasp.clearance, 0.1) << to_string(grasp.closest);
  for (const std::vector<bool>& touching :
       {std::vector<bool>{true, false, true}, std::vector<bool>{false, false, false},
        std::vector<bool>{true, true, true}}) {
    const int tips = static_cast<int>(std::count(touching.begin(), touching.end(), true));
    int culled_queries = 0;
    int checks = 0;
    // The object turned and shifted under the fixed hand: clear, near and overlapping.
    for (int i = 0; i < 40; ++i) {
      const Pose2 X_WO{Vec2(0.02 * (i % 7) - 0.06, 0.015 * (i % 5)), 0.01 * i - 0.2};
      const ClearanceReport a = culled.check(X_WO, g.q, touching);
      const ClearanceReport b = every.check(X_WO, g.q, touching);
      EXPECT_EQ(b.queries, (12 - tips) * caps + 3 * 16);
      EXPECT_EQ(b.pairs, 12 - tips + 3 * 16);
      EXPECT_EQ(a.pairs, b.pairs);
      EXPECT_LE(a.queries, b.queries);
      EXPECT_NEAR(a.clearance, b.clearance, 1e-6);
      if (a.clearance > 1e-6) {
        EXPECT_EQ(to_string(a.closest), to_string(b.closest));
      }
      culled_queries += a.queries;
      ++checks;
    }
    std::printf("touching %d tips: %d queries per check culled, %d without\n", tips,
                culled_queries / checks, (12 - tips) * caps + 48);
  }
}

TEST(InterferenceQueries, CheckFingerInvolvesOnlyThatFinger) {
  // Fingers 2 and 3 cross each other; finger 1 is clear of both and of the object.
  const Model model = model_of(make_ellipse(4.0, 2.5), 1e-3,
                               {finger(Pose2{Vec2(-8.0, 6.0), 0.0}, {1.0, 1.0, 1.0}, 0.2, 0.3),
                                finger(Pose2{Vec2(6.0, 6.0), 0.0}, {1.0, 1.0, 1.0}, 0.2, 0.3),
                                finger(Pose2{Vec2(7.5, 5.0), kPi / 2}, {1.0, 1.0, 1.0}, 0.2, 0.3)});
  const std::vector<bool> touching{false, false, false};
  for (const bool cull : {true, false}) {
    const InterferenceChecker checker = InterferenceTesting::make(model, cull);
    const ClearanceReport all = checker.check(Pose2{}, kStraight3, touching);
    EXPECT_EQ(all.clearance, 0.0);
    EXPECT_EQ(to_string(all.closest).find("finger 1"), std::string::npos);
    const ClearanceReport one = checker.check_finger(0, Pose2{}, kStraight3, touching);
    EXPECT_GT(one.clearance, 1.0);
    EXPECT_EQ(to_string(one.closest).rfind("finger 1", 0), 0u) << to_string(one.closest);
    EXPECT_EQ(one.pairs, 4 + 2 * 16);
    if (!cull) {
      EXPECT_EQ(one.queries, 4 * checker.boundary_piece_count() + 2 * 16);
    }
    const ClearanceReport two = checker.check_finger(1, Pose2{}, kStraight3, {false, true, false});
    EXPECT_EQ(two.clearance, 0.0);
    EXPECT_EQ(two.pairs, 3 + 2 * 16);
  }
}

TEST(InterferenceQueries, RejectsBadInput) {
  const Grasp g = three_finger_grasp(1e-2);
  const InterferenceChecker checker(g.model);
  EXPECT_THROW(checker.check(Pose2{}, g.q, {true, true}), std::invalid_argument);
  EXPECT_THROW(checker.check(Pose2{}, std::span(g.q).first(2), {true, true, true}),
               std::invalid_argument);
  auto bad = g.q;
  bad[1][2] = std::nan("");
  EXPECT_THROW(checker.check(Pose2{}, bad, {true, true, true}), std::invalid_argument);
  EXPECT_THROW(checker.check(Pose2{Vec2(0.0, std::nan("")), 0.0}, g.q, {true, true, true}),
               std::invalid_argument);
  EXPECT_THROW(checker.check_finger(3, Pose2{}, g.q, {true, true, true}), std::invalid_argument);
}

// Self-interference. Links {2, 2, 1}, width 0.2, tip radius 0.3, base at the origin along x.
// q = (0, π/2, 0.9π): joint 2 at (2, 0), joint 3 at (2, 2), the tip centre at
// (2 + cos 1.4π, 2 + sin 1.4π) ≈ (1.691, 1.049): 0.309 from link 2's axis x = 2 (less than
// 0.1 + 0.3, an overlap), 1.049 − 0.4 from link 1, and link 3 stays above y = 1.
// q = (0, 0.9π, 0.9π) with links {2, 2, 2}: link 3 runs from (0.098, 0.618) to
// (1.716, −0.558) across link 1, while the tip keeps 0.158 from link 1 and 0.218 from link 2.
Model self_model(bool self, std::vector<FingerModel> fingers) {
  Model m = model_of(make_ellipse(4.0, 2.5), 1e-3, std::move(fingers));
  m.self_interference = self;
  return m;
}

const Pose2 kFarObject{Vec2(0.0, 100.0), 0.0};

TEST(InterferenceSelf, TipCrossingItsOwnLinkTwo) {
  const std::array<double, 3> q{0.0, kPi / 2, 0.9 * kPi};
  const FingerModel f = finger(Pose2{}, {2.0, 2.0, 1.0}, 0.2, 0.3);
  // The geometry stated above.
  const FingerKinematics k = forward_kinematics(f, q);
  ASSERT_LT(std::fabs(k.tip_centre().x() - 2.0), 0.1 + 0.3);
  ASSERT_GT(k.tip_centre().y() - 0.1 - 0.3, 0.5);
  for (const bool cull : {true, false}) {
    SCOPED_TRACE(cull ? "culled" : "every pair");
    const InterferenceChecker on = InterferenceTesting::make(self_model(true, {f}), cull);
    const ClearanceReport rep = on.check(kFarObject, std::span(&q, 1), {false});
    EXPECT_EQ(rep.clearance, 0.0);
    EXPECT_EQ(to_string(rep.closest), "finger 1 tip / finger 1 link 2");
    EXPECT_EQ(rep.pairs, 4 + 3);
    const ClearanceReport one = on.check_finger(0, kFarObject, std::span(&q, 1), {false});
    EXPECT_EQ(one.clearance, 0.0);
    EXPECT_EQ(to_string(one.closest), "finger 1 tip / finger 1 link 2");
    // Off: only the object, 100 away, is checked.
    const InterferenceChecker off = InterferenceTesting::make(self_model(false, {f}), cull);
    const ClearanceReport free = off.check(kFarObject, std::span(&q, 1), {false});
    EXPECT_GT(free.clearance, 90.0);
    EXPECT_EQ(to_string(free.closest).find("/ finger 1"), std::string::npos)
        << to_string(free.closest);
    EXPECT_EQ(free.pairs, 4);
  }
}

TEST(InterferenceSelf, LinkThreeCrossingLinkOne) {
  const std::array<double, 3> q{0.0, 0.9 * kPi, 0.9 * kPi};
  const FingerModel f = finger(Pose2{}, {2.0, 2.0, 2.0}, 0.2, 0.3);
  const FingerKinematics k = forward_kinematics(f, q);
  ASSERT_GT(k.joints[2].y(), 0.5);
  ASSERT_LT(k.tip_centre().y(), -0.5);
  ASSERT_GT(k.tip_centre().x(), 1.0);
  ASSERT_LT(k.tip_centre().x(), 2.0);
  for (const bool cull : {true, false}) {
    const InterferenceChecker on = InterferenceTesting::make(self_model(true, {f}), cull);
    const ClearanceReport rep = on.check(kFarObject, std::span(&q, 1), {false});
    EXPECT_EQ(rep.clearance, 0.0);
    EXPECT_EQ(to_string(rep.closest), "finger 1 link 1 / finger 1 link 3");
  }
  const InterferenceChecker off(self_model(false, {f}));
  EXPECT_GT(off.check(kFarObject, std::span(&q, 1), {false}).clearance, 90.0);
}

// Tiny bits-to-double, so the postures do not depend on the standard library's distributions.
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

// Random postures of three fingers around the ellipse, self pairs included: culling gives
// the minimum of every pair, and the counts follow the header's formula.
TEST(InterferenceSelf, CullingAgreesWithEveryPairOnRandomPostures) {
  Grasp g = three_finger_grasp(1e-3);
  g.model.self_interference = true;
  const InterferenceChecker culled(g.model);
  const InterferenceChecker every = InterferenceTesting::make(g.model, false);
  const int caps = every.boundary_piece_count();
  std::mt19937_64 rng(20240611);
  int self_closest = 0;
  int zero = 0;
  for (int i = 0; i < 300; ++i) {
    auto q = g.q;
    for (auto& qi : q) {
      for (double& v : qi) v += uniform(rng, -kPi, kPi) * (i % 3 == 0 ? 1.0 : 0.1);
    }
    const std::vector<bool> touching{(i & 1) != 0, (i & 2) != 0, false};
    const int tips = static_cast<int>(std::count(touching.begin(), touching.end(), true));
    // The object in the grasp's place for a quarter of the postures, else far away.
    const Pose2 X_WO = i % 4 == 0 ? Pose2{} : Pose2{Vec2(0.0, 40.0), 0.3};
    const ClearanceReport a = culled.check(X_WO, q, touching);
    const ClearanceReport b = every.check(X_WO, q, touching);
    SCOPED_TRACE("posture " + std::to_string(i));
    EXPECT_EQ(b.pairs, 12 - tips + 3 * 16 + 3 * 3);
    EXPECT_EQ(b.queries, (12 - tips) * caps + 3 * 16 + 3 * 3);
    EXPECT_EQ(a.pairs, b.pairs);
    EXPECT_LE(a.queries, b.queries);
    EXPECT_NEAR(a.clearance, b.clearance, 1e-6);
    if (a.clearance > 1e-6) {
      EXPECT_EQ(to_string(a.closest), to_string(b.closest));
    } else {
      ++zero;
    }
    const int f = i % 3;
    const ClearanceReport af = culled.check_finger(f, X_WO, q, touching);
    const ClearanceReport bf = every.check_finger(f, X_WO, q, touching);
    EXPECT_EQ(bf.pairs, 4 - (touching[f] ? 1 : 0) + 2 * 16 + 3);
    EXPECT_NEAR(af.clearance, bf.clearance, 1e-6);
    if (af.clearance > 1e-6) {
      EXPECT_EQ(to_string(af.closest), to_string(bf.closest));
    }
    const std::string me = "finger " + std::to_string(f + 1);
    if (bf.clearance > 1e-6 && to_string(bf.closest).rfind(me, 0) == 0 &&
        to_string(bf.closest).find("/ " + me) != std::string::npos) {
      ++self_closest;
    }
  }
  // The sample exercises the self pairs and the overlaps.
  std::printf(
      "%d of 300 postures overlap; a clear self pair was closest in check_finger %d times\n", zero,
      self_closest);
  EXPECT_GT(self_closest, 10);
  EXPECT_GT(zero, 10);
  EXPECT_LT(zero, 200);
}

// Without self-interference the reports are the same as before: the self pairs add
// nothing, culled or not, and each posture gives identical numbers from two checkers.
TEST(InterferenceSelf, OffChangesNothing) {
  const Grasp g = three_finger_grasp(1e-3);
  ASSERT_FALSE(g.model.self_interference);
  const InterferenceChecker every = InterferenceTesting::make(g.model, false);
  const ClearanceReport b = every.check(Pose2{}, g.q, {true, true, true});
  EXPECT_EQ(b.pairs, 9 + 3 * 16);
  EXPECT_EQ(b.queries, 9 * every.boundary_piece_count() + 3 * 16);
}

// check_finger(i) checks finger i's self pairs and no other finger's.
TEST(InterferenceSelf, CheckFingerCoversOnlyItsOwnSelfPairs) {
  // Finger 1 folded onto its link 2 (as above), finger 2 straight, finger 3 folded with
  // link 3 across link 1; all far apart and far from the object.
  const Model model =
      self_model(true, {finger(Pose2{Vec2(-20.0, 0.0), 0.0}, {2.0, 2.0, 1.0}, 0.2, 0.3),
                        finger(Pose2{Vec2(0.0, -20.0), 0.0}, {2.0, 2.0, 1.0}, 0.2, 0.3),
                        finger(Pose2{Vec2(20.0, 0.0), 0.0}, {2.0, 2.0, 2.0}, 0.2, 0.3)});
  const std::vector<std::array<double, 3>> q{
      {0.0, kPi / 2, 0.9 * kPi}, {0.0, 0.0, 0.0}, {0.0, 0.9 * kPi, 0.9 * kPi}};
  const std::vector<bool> touching{false, false, false};
  for (const bool cull : {true, false}) {
    const InterferenceChecker checker = InterferenceTesting::make(model, cull);
    const ClearanceReport all = checker.check(kFarObject, q, touching);
    EXPECT_EQ(all.clearance, 0.0);
    EXPECT_EQ(all.pairs, 12 + 3 * 16 + 9);
    const ClearanceReport one = checker.check_finger(0, kFarObject, q, touching);
    EXPECT_EQ(one.clearance, 0.0);
    EXPECT_EQ(to_string(one.closest), "finger 1 tip / finger 1 link 2");
    EXPECT_EQ(one.pairs, 4 + 2 * 16 + 3);
    // Finger 2 is straight and far from the others: its self pairs are clear, and the
    // folded fingers' self overlaps are not its pairs.
    const ClearanceReport two = checker.check_finger(1, kFarObject, q, touching);
    EXPECT_GT(two.clearance, 0.3);
    EXPECT_EQ(to_string(two.closest), "finger 2 tip / finger 2 link 2");
    EXPECT_EQ(two.pairs, 4 + 2 * 16 + 3);
    // q_3 = 0: the tip is 1 − 0.3 from link 2's end, and link 2's end is its closest point.
    EXPECT_NEAR(two.clearance, 1.0 - 0.3, kBox2d);
    const ClearanceReport three = checker.check_finger(2, kFarObject, q, touching);
    EXPECT_EQ(three.clearance, 0.0);
    EXPECT_EQ(to_string(three.closest), "finger 3 link 1 / finger 3 link 3");
  }
}

// Not a timed test: prints the time per check on the example's geometry.
TEST(InterferenceTiming, TimePerCheck) {
  const Grasp g = three_finger_grasp(1e-3);
  for (const bool cull : {true, false}) {
    const InterferenceChecker checker = InterferenceTesting::make(g.model, cull);
    const std::vector<bool> touching{true, true, true};
    const int n = cull ? 5000 : 500;
    double sum = 0.0;
    long queries = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      const ClearanceReport rep =
          checker.check(Pose2{Vec2::Zero(), 1e-6 * (i % 100)}, g.q, touching);
      sum += rep.clearance;
      queries += rep.queries;
    }
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
        n;
    std::printf(
        "check() %s: %.2f us, %.1f Box2D queries per check (%zu pieces, %d caps; "
        "clearance %.4f)\n",
        cull ? "culled" : "every pair", us, static_cast<double>(queries) / n,
        checker.object_pieces().size(), checker.boundary_piece_count(), sum / n);
    EXPECT_GT(sum, 0.0);
  }
}

}  // namespace
}  // namespace fingergait::sim
