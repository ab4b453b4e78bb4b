// Tests sim/src/grasp.cpp: which fingers touch, the grasp report of the touching fingers
// against the GLPK force-closure reference (on tests/support's own grasp map) and the closed
// form of ε for two antipodal fingers on a disk, the modes as finger masks, and the texts.
#include "fingergait/sim/grasp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fingergait/core/types.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"
#include "support/three_finger_disk.h"

namespace fingergait::sim {
namespace {

// Three contacts, touching as `touching` says, at parameters u.
State state_of(const std::vector<bool>& touching, const std::vector<double>& u) {
  State s;
  for (std::size_t i = 0; i < touching.size(); ++i) {
    s.q.push_back({0.0, 0.0, 0.0});
    s.contacts.push_back(Contact{touching[i], u[i], 0.0});
  }
  return s;
}

// GLPK's verdict on the contacts at u of the disk R = 2 at μ.
bool lp_closed(const std::vector<double>& u, double mu) {
  return test_support::lp_force_closure(test_support::ellipse_grasp_map(2.0, 2.0, mu, u));
}

TEST(Grasp, TouchingFingersAndMask) {
  const State s = state_of({true, false, true}, {0.0, 1.0, 2.0});
  EXPECT_EQ(touching_fingers(s), (std::vector<int>{0, 2}));
  EXPECT_EQ(touching_mask(s), (std::vector<bool>{true, false, true}));
  EXPECT_TRUE(touching_fingers(state_of({false, false, false}, {0, 0, 0})).empty());
  EXPECT_TRUE(touching_mask(State{}).empty());
}

// Fingers 2 and 3 (indices 1, 2) antipodal on the disk at μ = 0.7: force-closure, its one
// mode the two fingers (bits 1 and 2, not the contacts' 0 and 1), and ε = μ/√(2 + μ²) (the
// tetrahedron of the four edge wrenches in force units; tests/core/epsilon_test.cpp).
TEST(Grasp, AntipodalFingersOnTheDisk) {
  const Model m = test_support::three_finger_disk();
  const State s = state_of({false, true, true}, {2.0, 0.4, 0.4 + kPi});
  ASSERT_TRUE(lp_closed({0.4, 0.4 + kPi}, m.mu));
  const GraspReport g = grasp_report(m, s);
  EXPECT_TRUE(g.fc);
  EXPECT_EQ(g.modes, (std::vector<ContactMask>{0b110}));
  EXPECT_NEAR(g.epsilon, m.mu / std::sqrt(2.0 + m.mu * m.mu), 1e-14);
}

// All three at the home contacts, 120° apart: every pair is force-closure at μ = 0.7 (two
// contacts hold the disk iff 110° to 250° apart), so the modes are the three pairs, and the
// whole grasp's ε is at least each pair's (its hull holds theirs).
TEST(Grasp, ThreeHomeContactsHaveThePairsAsModes) {
  const Model m = test_support::three_finger_disk();
  const std::vector<double> u{kPi / 2, kPi / 2 + 2 * kPi / 3, kPi / 2 + 4 * kPi / 3};
  const GraspReport g = grasp_report(m, state_of({true, true, true}, u));
  ASSERT_TRUE(lp_closed(u, m.mu));
  EXPECT_TRUE(g.fc);
  EXPECT_EQ(g.modes, (std::vector<ContactMask>{0b011, 0b101, 0b110}));
  for (const auto& [i, j] : {std::pair{0, 1}, {0, 2}, {1, 2}}) {
    ASSERT_TRUE(lp_closed({u[i], u[j]}, m.mu));
    std::vector<bool> pair(3, false);
    pair[i] = pair[j] = true;
    const GraspReport p = grasp_report(m, state_of(pair, u));
    EXPECT_TRUE(p.fc);
    EXPECT_EQ(p.modes, std::vector<ContactMask>{(ContactMask{1} << i) | (ContactMask{1} << j)});
    EXPECT_GT(p.epsilon, 0.0);
    EXPECT_GE(g.epsilon, p.epsilon - 1e-15);
  }
  // A pair 120° apart needs 2 atan μ ≥ 60°, μ ≥ tan 30° ≈ 0.577: at μ = 0.5 no pair holds,
  // but the three together do (their normals positively span the plane and friction takes
  // the torque): one mode of all three fingers.
  Model low = m;
  low.mu = 0.5;
  ASSERT_FALSE(lp_closed({u[0], u[1]}, low.mu));
  ASSERT_TRUE(lp_closed(u, low.mu));
  const GraspReport three = grasp_report(low, state_of({true, true, true}, u));
  EXPECT_TRUE(three.fc);
  EXPECT_EQ(three.modes, std::vector<ContactMask>{0b111});
}

TEST(Grasp, WithoutForceClosureNoModesAndNoMargin) {
  const Model m = test_support::three_finger_disk();
  // One finger in touch; then two only 40° apart (outside 110° to 250°).
  for (const State& s : {state_of({true, false, false}, {0.0, 0.0, 0.0}),
                         state_of({true, true, false}, {0.0, 0.7, 0.0})}) {
    const GraspReport g = grasp_report(m, s);
    EXPECT_FALSE(g.fc);
    EXPECT_TRUE(g.modes.empty());
    EXPECT_EQ(g.epsilon, 0.0);
  }
  EXPECT_FALSE(lp_closed({0.0, 0.7}, m.mu));
}

TEST(Grasp, FingerAndContactLists) {
  EXPECT_EQ(finger_list({0, 2}), "{1,3}");
  EXPECT_EQ(finger_list({4}), "{5}");
  EXPECT_EQ(finger_list({}), "{}");
  const State s = state_of({true, false, true}, {1.56204, 0.0, 4.84512});
  EXPECT_EQ(contact_list(s, {0, 2}), "{1: u = 1.562, 3: u = 4.845}");
  EXPECT_EQ(contact_list(s, {2}), "{3: u = 4.845}");
  EXPECT_EQ(contact_list(s, {}), "{}");
}

}  // namespace
}  // namespace fingergait::sim
