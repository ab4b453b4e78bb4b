// Tests sim/src/placement.cpp: the postures that reach a contact (and its approach) and the
// one the engine chooses, against forward kinematics and a brute-force clearance search.
#include "fingergait/sim/placement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fingergait/sim/hand.h"
#include "support/three_finger_disk.h"

namespace fingergait::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Model three_fingers() { return test_support::three_finger_disk(); }

FingerPlacement engine_chooses() {
  FingerPlacement p;
  p.u = 0.0;
  p.choose_phi3 = true;
  p.choose_elbow = true;
  return p;
}

TEST(Placement, EveryPostureTouchesTheContactAlongItsNormal) {
  const Model m = three_fingers();
  const Pose2 X_WO{Vec2(0.1, -0.2), 0.3};
  const double u = 90.0 * kDeg;
  const std::vector<Posture> postures =
      reachable_postures(m, 0, X_WO, u, engine_chooses(), Approach{0.3, 10});
  ASSERT_GT(postures.size(), 4u);
  const Vec2 n_W = rotate(X_WO.theta, m.curve->inward_normal(u));
  const Vec2 c_W = transform(X_WO, m.curve->point(u)) - 0.7 * n_W;
  for (const Posture& p : postures) {
    const FingerKinematics k = forward_kinematics(m.fingers[0], p.q);
    EXPECT_NEAR((k.tip_centre() - c_W).norm(), 0.0, 1e-12);
    EXPECT_NEAR(std::remainder(k.phi[2] - p.phi3, kTwoPi), 0.0, 1e-12);
    EXPECT_EQ(p.q[1] >= 0 ? 1 : -1, p.elbow);
    // The contact on the tip faces the object: ψ + φ_3 is the inward normal's angle.
    EXPECT_TRUE(p.contact.touching);
    EXPECT_EQ(p.contact.u, u);
    EXPECT_NEAR(std::remainder(p.contact.psi + p.phi3 - std::atan2(n_W.y(), n_W.x()), kTwoPi), 0.0,
                1e-12);
    // Within ±60° of the normal, in 5° steps.
    const double off = std::remainder(p.phi3 - std::atan2(n_W.y(), n_W.x()), kTwoPi) / kDeg;
    EXPECT_LE(std::abs(off), 60.0 + 1e-9);
    EXPECT_NEAR(off / 5.0, std::round(off / 5.0), 1e-9);
    // The approach: 10 samples on the straight line down the normal, link 3 fixed.
    ASSERT_EQ(p.approach.size(), 10u);
    const FingerKinematics above = forward_kinematics(m.fingers[0], p.q_above);
    EXPECT_NEAR((above.tip_centre() - (c_W - 0.3 * n_W)).norm(), 0.0, 1e-12);
    for (std::size_t s = 0; s < p.approach.size(); ++s) {
      const FingerKinematics ks = forward_kinematics(m.fingers[0], p.approach[s]);
      const double along = 0.3 * (1.0 - static_cast<double>(s + 1) / 10.0);
      EXPECT_NEAR((ks.tip_centre() - (c_W - along * n_W)).norm(), 0.0, 1e-12);
      EXPECT_NEAR(std::remainder(ks.phi[2] - k.phi[2], kTwoPi), 0.0, 1e-12);
    }
    EXPECT_NEAR((forward_kinematics(m.fingers[0], p.approach.back()).tip_centre() - c_W).norm(),
                0.0, 1e-12);
  }
}

TEST(Placement, AGivenPostureIsTheOnlyCandidate) {
  const Model m = three_fingers();
  FingerPlacement p;
  p.u = 90.0 * kDeg;
  p.phi3 = -90.0 * kDeg;
  p.elbow = 1;
  const std::vector<Posture> postures = reachable_postures(m, 0, Pose2{}, *p.u, p, Approach{});
  ASSERT_EQ(postures.size(), 1u);
  EXPECT_EQ(postures[0].phi3, p.phi3);
  EXPECT_TRUE(postures[0].approach.empty());
  EXPECT_EQ(postures[0].q, postures[0].q_above);
  // The other elbow is not tried when the elbow is given.
  p.elbow = -1;
  const std::vector<Posture> other = reachable_postures(m, 0, Pose2{}, *p.u, p, Approach{});
  ASSERT_EQ(other.size(), 1u);
  EXPECT_LT(other[0].q[1], 0.0);
}

TEST(Placement, OutOfReachGivesNoPosture) {
  const Model m = three_fingers();
  // Finger 1's base is at 90°, 7 from the centre: the far side of the disk (u = 270°) is
  // 7 + 2 + 0.7 = 9.7 away, beyond its reach of 5.5.
  const std::vector<Posture> far =
      reachable_postures(m, 0, Pose2{}, 270.0 * kDeg, engine_chooses(), Approach{0.3, 10});
  EXPECT_TRUE(far.empty());
  // A contact it reaches (the tip centre at (0, 2.7), 4.3 from the base), but not the
  // approach point 10 above it, (0, 12.7), 5.7 from the base.
  const std::vector<Posture> near =
      reachable_postures(m, 0, Pose2{}, 90.0 * kDeg, engine_chooses(), Approach{0.0, 1});
  EXPECT_FALSE(near.empty());
  const std::vector<Posture> lifted =
      reachable_postures(m, 0, Pose2{}, 90.0 * kDeg, engine_chooses(), Approach{10.0, 10});
  EXPECT_TRUE(lifted.empty());
  const std::string message =
      unreachable_target_message(0, 270.0 * kDeg, engine_chooses(), 0.3, Pose2{});
  EXPECT_EQ(message.rfind("finger 1 cannot reach its target u = 4.71238898038469 in any "
                          "posture the engine tries, or the approach point 0.3 above it, with "
                          "the object at (x = 0, y = 0, theta = 0°)",
                          0),
            0u)
      << message;
}

TEST(Placement, TheEngineTakesTheClearestReachablePosture) {
  const Model m = three_fingers();
  const InterferenceChecker checker(m);
  // Fingers 2 and 3 hold the disk at 210° and 330°; finger 1 is placed at 60°.
  std::vector<std::array<double, 3>> q(3);
  std::vector<bool> touching{false, true, true};
  for (int i = 1; i < 3; ++i) {
    FingerPlacement p;
    p.u = (i == 1 ? 210.0 : 330.0) * kDeg;
    p.phi3 = *p.u + std::numbers::pi;
    const std::vector<Posture> at = reachable_postures(m, i, Pose2{}, *p.u, p, Approach{});
    ASSERT_EQ(at.size(), 1u);
    q[static_cast<std::size_t>(i)] = at[0].q;
  }
  FingerPlacement p = engine_chooses();
  p.u = 60.0 * kDeg;
  const Approach approach{0.3, 10};
  const auto choice = choose_posture(m, checker, Pose2{}, q, touching, 0, *p.u, p, approach);
  ASSERT_TRUE(choice);
  // Brute force: every reachable posture's clearance at the contact and above it.
  double best = -1.0;
  for (const Posture& posture : reachable_postures(m, 0, Pose2{}, *p.u, p, approach)) {
    std::vector<std::array<double, 3>> qs = q;
    std::vector<bool> t = touching;
    qs[0] = posture.q;
    t[0] = true;
    double c = checker.check_finger(0, Pose2{}, qs, t).clearance;
    qs[0] = posture.q_above;
    t[0] = false;
    c = std::min(c, checker.check_finger(0, Pose2{}, qs, t).clearance);
    best = std::max(best, c);
  }
  EXPECT_EQ(choice->clearance, best);
  EXPECT_GT(choice->clearance, 0.0);
  EXPECT_TRUE(choice->closest.has_value());
  EXPECT_EQ(choice->posture.contact.u, *p.u);
}

}  // namespace
}  // namespace fingergait::sim
