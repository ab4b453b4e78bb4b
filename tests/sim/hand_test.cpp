// Tests sim/src/hand.cpp: forward kinematics and its Jacobian, inverse kinematics.
#include "fingergait/sim/hand.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <random>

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

}  // namespace
}  // namespace fingergait::sim
