// Tests sim/src/gait.cpp: a gait as a checked motion — the force-closure condition of a
// lift, the lift, transfer and approach samples, the landing contact, via points, and the
// transfer around another finger that blocks the direct joint-space line.
#include "gait.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fingergait/sim/hand.h"
#include "fingergait/sim/placement.h"
#include "support/three_finger_disk.h"

namespace fingergait::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::array<double, 3> kParked{-1.0, 2.0, -1.0};

Vec2 unit(double a) { return Vec2(std::cos(a), std::sin(a)); }

Model three_fingers() { return test_support::three_finger_disk(); }

// Finger i (0-based) in contact at u_deg with link 3 along the inward normal, or parked.
State grasp(const Model& m, const std::array<std::optional<double>, 3>& u_deg) {
  State s;
  s.q.resize(3);
  s.contacts.resize(3);
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!u_deg[k]) {
      s.q[k] = kParked;
      continue;
    }
    FingerPlacement p;
    p.u = *u_deg[k] * kDeg;
    p.phi3 = *p.u + std::numbers::pi;
    const std::vector<Posture> at = reachable_postures(m, i, s.X_WO, *p.u, p, Approach{});
    EXPECT_EQ(at.size(), 1u);
    s.q[k] = at.at(0).q;
    s.contacts[k] = at.at(0).contact;
  }
  return s;
}

GaitPhase place(int finger, double u_deg) {
  GaitPhase g;
  g.finger = finger;
  g.target.u = u_deg * kDeg;
  g.target.phi3 = g.target.u.value() + std::numbers::pi;
  g.samples = 20;
  return g;
}

// Every sample's clearance is what the checker says, and positive.
void expect_checked(const Model& m, const InterferenceChecker& checker, const State& s,
                    const GaitPhase& g, const GaitMotion& motion) {
  ASSERT_EQ(motion.q.size(), motion.clearance.size());
  const auto f = static_cast<std::size_t>(g.finger);
  const std::size_t lift = static_cast<std::size_t>(motion.lift_samples);
  const std::size_t transfer_end = lift + static_cast<std::size_t>(motion.transfer_samples);
  for (std::size_t k = 0; k < motion.q.size(); ++k) {
    std::vector<std::array<double, 3>> q = s.q;
    std::vector<bool> touching;
    for (const Contact& c : s.contacts) touching.push_back(c.touching);
    q[f] = motion.q[k];
    // The tip is exempt from the object only along the normal (lift and approach).
    touching[f] = k < lift || k >= transfer_end;
    const ClearanceReport c = checker.check(s.X_WO, q, touching);
    EXPECT_EQ(c.clearance, motion.clearance[k]) << "sample " << k;
    EXPECT_GT(motion.clearance[k], 0.0) << "sample " << k;
  }
  (void)m;
}

TEST(Gait, LiftNeedsTheOthersForceClosure) {
  // Fingers 2 and 3 at 235° and 305° are 70° apart: not force-closure without finger 1.
  const Model m = three_fingers();
  const InterferenceChecker checker(m);
  const State s = grasp(m, {90.0, 235.0, 305.0});
  GaitPhase g;
  g.finger = 0;
  g.target.joints = kParked;
  const GaitOutcome out = plan_gait(m, checker, s, g);
  ASSERT_FALSE(out.motion);
  EXPECT_EQ(out.kind, FailureKind::force_closure);
  char expected[128];
  std::snprintf(expected, sizeof expected,
                "cannot lift finger 1: the remaining contacts {2: u = %.4g, 3: u = %.4g} are not "
                "force-closure (ε was ",
                235.0 * kDeg, 305.0 * kDeg);
  EXPECT_EQ(out.cause.rfind(expected, 0), 0u) << out.cause;
}

TEST(Gait, PlacingAFingerLandsOnItsContact) {
  const Model m = three_fingers();
  const InterferenceChecker checker(m);
  const State s = grasp(m, {90.0, 210.0, std::nullopt});
  const GaitPhase g = place(2, 330.0);
  const GaitOutcome out = plan_gait(m, checker, s, g);
  ASSERT_TRUE(out.motion) << out.cause;
  const GaitMotion& motion = *out.motion;
  EXPECT_EQ(motion.lift_samples, 0);  // finger 3 was in the air
  EXPECT_TRUE(motion.direct_transfer);
  EXPECT_EQ(motion.transfer_samples, g.samples);
  EXPECT_EQ(motion.q.size(), static_cast<std::size_t>(2 * g.samples));
  ASSERT_TRUE(motion.landing);
  EXPECT_EQ(motion.landing->u, 330.0 * kDeg);
  const Vec2 tip = forward_kinematics(m.fingers[2], motion.q.back()).tip_centre();
  EXPECT_NEAR((tip - 2.7 * unit(330.0 * kDeg)).norm(), 0.0, 1e-12);
  expect_checked(m, checker, s, g, motion);
  EXPECT_GT(out.clearance_queries, 0);
}

TEST(Gait, LiftingAndParkingBacksOffAlongTheNormal) {
  const Model m = three_fingers();
  const InterferenceChecker checker(m);
  const State s = grasp(m, {90.0, 210.0, 330.0});
  GaitPhase g;
  g.finger = 0;
  g.target.joints = kParked;
  g.lift = 0.4;
  g.samples = 8;
  const GaitOutcome out = plan_gait(m, checker, s, g);
  ASSERT_TRUE(out.motion) << out.cause;
  const GaitMotion& motion = *out.motion;
  EXPECT_EQ(motion.lift_samples, 8);
  EXPECT_FALSE(motion.landing);
  EXPECT_EQ(motion.q.back(), kParked);
  // The lift's samples are on the normal through the contact, 0.05 apart.
  const Vec2 c0 = forward_kinematics(m.fingers[0], s.q[0]).tip_centre();
  for (int k = 0; k < 8; ++k) {
    const Vec2 c =
        forward_kinematics(m.fingers[0], motion.q[static_cast<std::size_t>(k)]).tip_centre();
    EXPECT_NEAR((c - (c0 + 0.05 * (k + 1) * unit(90.0 * kDeg))).norm(), 0.0, 1e-12);
  }
  expect_checked(m, checker, s, g, motion);
}

TEST(Gait, ViaTipPositionsArePassedThroughInOrder) {
  const Model m = three_fingers();
  const InterferenceChecker checker(m);
  const State s = grasp(m, {90.0, 210.0, std::nullopt});
  GaitPhase g = place(2, 330.0);
  g.via = {Vec2(4.5, -1.0), Vec2(3.5, -3.0)};
  const GaitOutcome out = plan_gait(m, checker, s, g);
  ASSERT_TRUE(out.motion) << out.cause;
  std::size_t next = 0;
  for (const auto& q : out.motion->q) {
    if (next == g.via.size()) break;
    const Vec2 tip = forward_kinematics(m.fingers[2], q).tip_centre();
    if ((tip - g.via[next]).norm() < 1e-9) ++next;
  }
  EXPECT_EQ(next, g.via.size());
  expect_checked(m, checker, s, g, *out.motion);

  // A via point out of the finger's reach is named.
  GaitPhase far = g;
  far.via = {Vec2(-9.0, 4.0)};
  const GaitOutcome none = plan_gait(m, checker, s, far);
  ASSERT_FALSE(none.motion);
  EXPECT_EQ(none.kind, FailureKind::unreachable);
  EXPECT_NE(none.cause.find("via[0] (-9, 4) in the object frame is out of reach"),
            std::string::npos)
      << none.cause;
}

TEST(Gait, AnUnreachableTargetHasTheLoadersMessage) {
  const Model m = three_fingers();
  const InterferenceChecker checker(m);
  const State s = grasp(m, {90.0, 210.0, 330.0});
  const GaitOutcome out = plan_gait(m, checker, s, place(2, 150.0));
  ASSERT_FALSE(out.motion);
  EXPECT_EQ(out.kind, FailureKind::unreachable);
  EXPECT_EQ(out.cause,
            "gait of finger 3: " +
                unreachable_target_message(2, 150.0 * kDeg, place(2, 150.0).target, 0.3, s.X_WO));
}

// A transfer whose direct joint-space line passes through another finger: found by a
// deterministic search over parking postures, then planned around it.
TEST(Gait, ATransferBlockedByAnotherFingerGoesAroundIt) {
  const Model m = three_fingers();
  const InterferenceChecker checker(m);
  State s = grasp(m, {90.0, 210.0, std::nullopt});
  const GaitPhase g = place(2, 330.0);
  // Finger 3 starts parked at postures from a grid; keep the first whose direct line to the
  // target's approach posture is blocked while both ends are clear.
  FingerPlacement target = g.target;
  const std::vector<Posture> at =
      reachable_postures(m, 2, s.X_WO, *target.u, target, Approach{g.lift, g.samples});
  ASSERT_EQ(at.size(), 1u);
  const std::array<double, 3> q_to = at[0].q_above;
  std::vector<bool> touching{true, true, false};
  const auto clear = [&](const std::array<double, 3>& q) {
    std::vector<std::array<double, 3>> qs = s.q;
    qs[2] = q;
    return checker.check(s.X_WO, qs, touching).clearance > 0.0;
  };
  std::optional<std::array<double, 3>> start;
  for (int a = -6; a <= 6 && !start; ++a)
    for (int b = -6; b <= 6 && !start; ++b)
      for (int c = -3; c <= 3 && !start; ++c) {
        const std::array<double, 3> q{a * 0.5, b * 0.5, c * 1.0};
        if (joint_outside_limits(m.fingers[2], q) >= 0 || !clear(q)) continue;
        bool blocked = false;
        for (int k = 1; k <= 200 && !blocked; ++k) {
          std::array<double, 3> qk;
          for (std::size_t j = 0; j < 3; ++j)
            qk[j] = q[j] + k / 200.0 *
                               (joint_range(m.fingers[2], j)
                                    ? q_to[j] - q[j]  // within its range (gait_path.h)
                                    : std::remainder(q_to[j] - q[j], kTwoPi));
          blocked = !clear(qk);
        }
        if (blocked) start = q;
      }
  ASSERT_TRUE(start) << "no blocked transfer in the grid";
  s.q[2] = *start;
  const GaitOutcome out = plan_gait(m, checker, s, g);
  ASSERT_TRUE(out.motion) << out.cause;
  EXPECT_FALSE(out.motion->direct_transfer);
  EXPECT_GT(out.motion->planner_iterations, 0);
  expect_checked(m, checker, s, g, *out.motion);
  // Consecutive samples are close in joint space (angles modulo 2π): no jump through an
  // obstacle.
  std::array<double, 3> prev = *start;
  for (const auto& q : out.motion->q) {
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_LT(std::abs(std::remainder(q[j] - prev[j], kTwoPi)), 0.5);
    prev = q;
  }
  // Deterministic: the same gait, the same samples.
  const GaitOutcome again = plan_gait(m, checker, s, g);
  ASSERT_TRUE(again.motion);
  EXPECT_EQ(again.motion->q, out.motion->q);
}

}  // namespace
}  // namespace fingergait::sim
