// Tests sim/src/hand.cpp: forward kinematics and its Jacobian, inverse kinematics, joint ranges.
#include "fingergait/sim/hand.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace fingergait::sim {
namespace {

FingerModel test_finger() {
  FingerModel f;
  f.X_WB = Pose2{Vec2(1.0, -7.0), 1.2};
  f.links = {3.0, 2.5, 1.5};
  return f;
}

TEST(Hand, ForwardKinematicsClosedForm) {
  const FingerModel f = test_finger();
  const auto k = forward_kinematics(f, {0.3, -0.5, 0.2});
  const double p1 = 1.2 + 0.3, p2 = p1 - 0.5, p3 = p2 + 0.2;
  const Vec2 c = f.X_WB.p + 3.0 * Vec2(std::cos(p1), std::sin(p1)) +
                 2.5 * Vec2(std::cos(p2), std::sin(p2)) + 1.5 * Vec2(std::cos(p3), std::sin(p3));
  EXPECT_NEAR((k.tip_centre() - c).norm(), 0.0, 1e-14);
  EXPECT_NEAR(k.phi[2], p3, 1e-15);
}

TEST(Hand, JacobianMatchesFiniteDifferences) {
  const FingerModel f = test_finger();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (int trial = 0; trial < 100; ++trial) {
    const std::array<double, 3> q{angle(rng), angle(rng), angle(rng)};
    const auto k = forward_kinematics(f, q);
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-6;
      auto qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const auto kp = forward_kinematics(f, qp), km = forward_kinematics(f, qm);
      const Vec2 dc = (kp.tip_centre() - km.tip_centre()) / (2 * h);
      EXPECT_NEAR(k.J(0, j), dc.x(), 1e-8);
      EXPECT_NEAR(k.J(1, j), dc.y(), 1e-8);
      EXPECT_NEAR(k.J(2, j), (kp.phi[2] - km.phi[2]) / (2 * h), 1e-8);
    }
    EXPECT_NEAR(k.J.determinant(), 3.0 * 2.5 * std::sin(q[1]), 1e-10) << "det J = l1 l2 sin q2";
  }
}

TEST(Hand, InverseKinematicsRoundTrip) {
  const FingerModel f = test_finger();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (int trial = 0; trial < 200; ++trial) {
    const std::array<double, 3> q{angle(rng), angle(rng), angle(rng)};
    const auto k = forward_kinematics(f, q);
    const auto sols = inverse_kinematics(f, k.tip_centre(), k.phi[2]);
    ASSERT_EQ(sols.size(), 2u);
    bool found = false;
    for (const auto& s : sols) {
      const auto ks = forward_kinematics(f, s);
      EXPECT_NEAR((ks.tip_centre() - k.tip_centre()).norm(), 0.0, 1e-12);
      EXPECT_NEAR(std::remainder(ks.phi[2] - k.phi[2], kTwoPi), 0.0, 1e-12);
      bool same = true;
      for (int j = 0; j < 3; ++j) same &= std::fabs(std::remainder(s[j] - q[j], kTwoPi)) < 1e-9;
      found |= same;
    }
    EXPECT_TRUE(found);
  }
  EXPECT_TRUE(inverse_kinematics(f, f.X_WB.p + Vec2(20, 0), 0.0).empty()) << "out of reach";
}

// Limits compared as q is; into_limits turns a joint by whole turns only where it is not
// already within them, and fails where no turn is.
TEST(Hand, JointsAreBroughtWithinTheirLimitsByWholeTurns) {
  FingerModel f;
  f.fold_limit.reset();  // the limits alone (the fold limit: the test below)
  f.limits = {JointLimits{kPi - 0.5, kPi + 0.5}, std::nullopt, JointLimits{-0.1, 0.1}};
  std::array<double, 3> q{-kPi + 0.25, 7.0, 0.05};  // wrapped as inverse kinematics gives it
  EXPECT_EQ(joint_outside_limits(f, q), 0);
  ASSERT_TRUE(into_limits(f, q));
  EXPECT_DOUBLE_EQ(q[0], kPi + 0.25);
  EXPECT_EQ(q[1], 7.0) << "a joint without limits is left as it is";
  EXPECT_EQ(q[2], 0.05);
  EXPECT_EQ(joint_outside_limits(f, q), -1);
  // Already within wide limits: not moved, although a turn would also be within them.
  f.limits[0] = JointLimits{-5.0, 5.0};
  std::array<double, 3> wide{1.0, 0.0, 0.0};
  ASSERT_TRUE(into_limits(f, wide));
  EXPECT_EQ(wide[0], 1.0);
  // No turn of joint 3 lies within ±0.1.
  std::array<double, 3> out{0.0, 0.0, 0.5};
  EXPECT_EQ(joint_outside_limits(f, out), 2);
  EXPECT_FALSE(into_limits(f, out));
}

// The fold limit: joints 2 and 3 within ±150° (and joint 1 free), every turn of a joint moved
// into it, limits intersected with it in their own turn, none without self-interference.
TEST(Hand, JointsTwoAndThreeKeepTheirFoldLimit) {
  FingerModel f = test_finger();
  ASSERT_TRUE(f.fold_limit);
  EXPECT_EQ(*f.fold_limit, 150.0 * kDeg);
  EXPECT_FALSE(joint_range(f, 0));
  for (std::size_t j = 1; j < 3; ++j) {
    ASSERT_TRUE(joint_range(f, j));
    EXPECT_EQ(joint_range(f, j)->lower, -kFoldLimit);
    EXPECT_EQ(joint_range(f, j)->upper, kFoldLimit);
  }
  std::array<double, 3> q{3.1, 2.0, -2.0};  // both within, joint 1 anywhere
  EXPECT_EQ(joint_outside_limits(f, q), -1);
  q = {3.1, 2.7, 0.0};  // 154.7°: folded past the limit
  EXPECT_EQ(joint_outside_limits(f, q), 1);
  EXPECT_FALSE(into_limits(f, q)) << "no turn of 154.7° lies within ±150°";
  EXPECT_EQ(joint_outside_words(f, q, 1),
            "joint 2 at 154.699°, outside its fold limit [-150°, 150°] (hand.self_interference)");
  q = {0.0, 0.5 + kTwoPi, -0.5 - 2 * kTwoPi};  // the same posture as (0, 0.5, −0.5)
  ASSERT_TRUE(into_limits(f, q));
  EXPECT_DOUBLE_EQ(q[1], 0.5);
  EXPECT_DOUBLE_EQ(q[2], -0.5);
  // Limits narrower than the fold are the range; wider ones are cut to it, in their turn.
  f.limits[1] = JointLimits{-0.2, 1.5};
  f.limits[2] = JointLimits{kTwoPi - 3.0, kTwoPi + 3.0};
  EXPECT_EQ(joint_range(f, 1)->lower, -0.2);
  EXPECT_EQ(joint_range(f, 1)->upper, 1.5);
  EXPECT_DOUBLE_EQ(joint_range(f, 2)->lower, kTwoPi - kFoldLimit);
  EXPECT_DOUBLE_EQ(joint_range(f, 2)->upper, kTwoPi + kFoldLimit);
  q = {0.0, 1.0, kTwoPi + 2.7};
  EXPECT_EQ(joint_outside_limits(f, q), 2);
  EXPECT_NE(joint_outside_words(f, q, 2).find("outside its fold limit [210°, 510°]"),
            std::string::npos)
      << joint_outside_words(f, q, 2);
  q = {0.0, 1.6, 0.0};
  EXPECT_EQ(joint_outside_words(f, q, 1),
            "joint 2 at 91.6732°, outside its limits [-11.4592°, 85.9437°]");
  // The bound named is the one passed: the limits' lower one, although the fold cuts their
  // upper one.
  f.limits[1] = JointLimits{-90.0 * kDeg, 200.0 * kDeg};
  q = {0.0, -100.0 * kDeg, 0.0};
  EXPECT_EQ(joint_outside_words(f, q, 1), "joint 2 at -100°, outside its limits [-90°, 200°]");
  q = {0.0, 160.0 * kDeg, 0.0};
  EXPECT_EQ(joint_outside_words(f, q, 1),
            "joint 2 at 160°, outside its fold limit [-150°, 150°] (hand.self_interference)");
  // Limits wholly in the fold: an empty range (the reader refuses it, fold_sides 0).
  f.limits[1] = JointLimits{2.7, 3.5};
  EXPECT_GT(joint_range(f, 1)->lower, joint_range(f, 1)->upper);
  // Without self-interference the joints turn freely again.
  f.fold_limit.reset();
  f.limits = {};
  EXPECT_FALSE(joint_range(f, 1));
  q = {0.0, 3.0, -3.0};
  EXPECT_EQ(joint_outside_limits(f, q), -1);
}

// fold_sides: the sides of the fold (±180° + 360° k) that limits reach into by more than a point.
TEST(Hand, FoldSidesCountTheIntervalsLimitsOverlap) {
  const auto sides = [](double lo_deg, double hi_deg) {
    return fold_sides(JointLimits{lo_deg * kDeg, hi_deg * kDeg}, kFoldLimit);
  };
  EXPECT_EQ(sides(-90, 120), 1);
  EXPECT_EQ(sides(-180, 180), 1);   // the fold's own ±180° at its ends: one side
  EXPECT_EQ(sides(160, 250), 1);    // one turn up: [210°, 250°]
  EXPECT_EQ(sides(-520, -400), 1);  // one turn down
  EXPECT_EQ(sides(160, 200), 0);    // wholly in the fold
  EXPECT_EQ(sides(150, 200), 0);    // touching it at a point: no range of positive width
  EXPECT_EQ(sides(120, 260), 2);    // across ±180°: a joint cannot pass from one to the other
  EXPECT_EQ(sides(-400, 400), 3);
}

// What the fold limit bounds, by an independent reference: the overlap of two adjacent links'
// rectangles (Sutherland–Hodgman clipping), which reaches (w/2) / sin((π − |q|)/2) from their
// joint, 1.93 link widths at the limit; and it grows without bound as |q| nears 180°.
TEST(Hand, AtTheFoldLimitAdjacentLinksOverlapOnlyNearTheirJoint) {
  using Poly = std::vector<Vec2>;
  const auto rect = [](const Vec2& a, const Vec2& b, double w) {
    const Vec2 e = (b - a).normalized();
    const Vec2 n(-e.y(), e.x());
    return Poly{a - 0.5 * w * n, b - 0.5 * w * n, b + 0.5 * w * n, a + 0.5 * w * n};
  };
  const auto clip = [](Poly subject, const Poly& clipper) {
    for (std::size_t i = 0; i < clipper.size() && !subject.empty(); ++i) {
      const Vec2 a = clipper[i], b = clipper[(i + 1) % clipper.size()];
      const auto side = [&](const Vec2& p) { return cross2(b - a, p - a); };
      Poly out;
      for (std::size_t k = 0; k < subject.size(); ++k) {
        const Vec2 p = subject[(k + subject.size() - 1) % subject.size()], c = subject[k];
        if (side(c) >= 0.0) {
          if (side(p) < 0.0) out.push_back(p + (c - p) * (side(p) / (side(p) - side(c))));
          out.push_back(c);
        } else if (side(p) >= 0.0) {
          out.push_back(p + (c - p) * (side(p) / (side(p) - side(c))));
        }
      }
      subject = out;
    }
    return subject;
  };
  FingerModel f = test_finger();
  f.link_width = 0.3;
  for (const double deg : {60.0, 120.0, 150.0, 170.0}) {
    const FingerKinematics k = forward_kinematics(f, {0.4, deg * kDeg, 0.0});
    const Poly overlap = clip(rect(k.joints[1], k.joints[2], f.link_width),
                              rect(k.joints[0], k.joints[1], f.link_width));
    double reach = 0.0;
    for (const Vec2& p : overlap) reach = std::max(reach, (p - k.joints[1]).norm());
    const double expected = 0.5 * f.link_width / std::sin(0.5 * (kPi - deg * kDeg));
    EXPECT_NEAR(reach, expected, 1e-9) << deg << "°";
    if (deg == 150.0) {
      EXPECT_NEAR(reach / f.link_width, 1.93185, 1e-5);
    }
  }
}

}  // namespace
}  // namespace fingergait::sim
