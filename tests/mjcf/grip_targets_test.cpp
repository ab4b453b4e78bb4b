// Tests mjcf/src/grip_targets.cpp through its header on what the export tests leave aside: the
// links' weight and the joints' armature and damping in the targets (closed forms: straight
// links under gravity, a joint moving as an exact quadratic in time, differentiated exactly by
// the three-point rule), a row at the time of the one before it, a load beyond a holder's
// limit counted (the friction cones' bound m g / (2 μ) on an antipodal pinch), unheld rows,
// and more holders than the squeeze takes refused.
#include "grip_targets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::mjcf {
namespace {

// A disk of radius 2 and `n` fingers with links 3, 2, 1 and their bases at angle 0 (link 1
// along +x at q = 0), one roll phase.
sim::Scenario disk_hand(std::size_t n) {
  sim::Scenario sc;
  sc.source = "g.yaml";
  sc.model.curve = make_circle(2.0);
  sc.model.mu = 0.3;
  for (std::size_t i = 0; i < n; ++i) {
    sim::FingerModel f;
    f.X_WB = Pose2{Vec2(-10.0, 3.0 * static_cast<double>(i)), 0.0};
    f.links = {3.0, 2.0, 1.0};
    sc.model.fingers.push_back(f);
  }
  sc.phases.emplace_back(sim::RollPhase{});
  return sc;
}

// A row at time t of phase 0, every finger at q and in the air.
sim::TrajectoryRow row_at(double t, std::size_t n, const std::array<double, 3>& q) {
  sim::TrajectoryRow r;
  r.t = t;
  r.q.assign(n, q);
  r.contacts.assign(n, sim::Contact{});
  r.slip.assign(n, 0.0);
  return r;
}

TEST(GripTargets, TheLinksWeightIsHeldByEveryJoint) {
  const sim::Scenario sc = disk_hand(1);
  const std::vector<sim::TrajectoryRow> rows{row_at(0.0, 1, {0, 0, 0}), row_at(0.1, 1, {0, 0, 0}),
                                             row_at(0.2, 1, {0, 0, 0})};
  MujocoSettings set;
  const double g = 9.81;
  const internal::CtrlTable table = internal::grip_targets(sc, rows, set, {}, Vec2(0.0, -g));
  ASSERT_EQ(table.ctrl.size(), 3u);
  // Straight links along +x: joints at x = 0, 3, 5, the links' centres at 1.5, 4 and 5.5; each
  // joint holds m g times the centres' lever arms beyond it.
  const double arms[3] = {1.5 + 4.0 + 5.5, (4.0 - 3.0) + (5.5 - 3.0), 5.5 - 5.0};
  for (const auto& c : table.ctrl) {
    ASSERT_EQ(c.size(), 3u);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(c[static_cast<std::size_t>(j)] * set.kp, set.link_mass * g * arms[j], 1e-9) << j;
  }
  EXPECT_EQ(table.unheld_rows, 0u);  // no finger touches: none to hold it
  EXPECT_EQ(table.t, (std::vector<double>{0.0, 0.1, 0.2}));
}

TEST(GripTargets, ArmatureAndDampingFollowTheJointsMotion) {
  const sim::Scenario sc = disk_hand(1);
  // q_2(t) = 0.1 + 0.5 t + 2 t²: q̇ = 0.5 + 4 t, q̈ = 4, exactly, by the three-point rule.
  const auto q2 = [](double t) { return 0.1 + 0.5 * t + 2.0 * t * t; };
  const double times[] = {0.0, 0.1, 0.25, 0.25, 0.4};  // the fourth row repeats the third's t
  std::vector<sim::TrajectoryRow> rows;
  for (const double t : times) rows.push_back(row_at(t, 1, {0.0, q2(t), 0.0}));
  MujocoSettings set;
  const internal::CtrlTable table = internal::grip_targets(sc, rows, set, {}, Vec2::Zero());
  ASSERT_EQ(table.ctrl.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    SCOPED_TRACE(k);
    const double t = rows[k].t;
    const double tau = set.armature * 4.0 + set.damping * (0.5 + 4.0 * t);
    EXPECT_NEAR(table.ctrl[k][1], q2(t) + tau / set.kp, 1e-9);
    EXPECT_NEAR(table.ctrl[k][0], 0.0, 1e-12);  // joints 1 and 3 at rest, no weight
    EXPECT_NEAR(table.ctrl[k][2], 0.0, 1e-12);
  }
  EXPECT_EQ(table.ctrl[3], table.ctrl[2]);
}

// Two fingers pinching the disk at u = 0 and π against gravity: friction must carry m g, so
// each normal force is at least m g / (2 μ) = 16.35.
std::vector<sim::TrajectoryRow> pinch_rows() {
  std::vector<sim::TrajectoryRow> rows;
  for (int k = 0; k < 3; ++k) {
    sim::TrajectoryRow r = row_at(0.1 * k, 2, {0.3, 0.4, 0.5});
    r.contacts[0].touching = r.contacts[1].touching = true;
    r.contacts[0].u = 0.0;
    r.contacts[1].u = kPi;
    rows.push_back(r);
  }
  return rows;
}

TEST(GripTargets, ALoadBeyondAHoldersLimitIsCounted) {
  sim::Scenario sc = disk_hand(2);
  const double g = 9.81;
  const double least = g / (2.0 * sc.model.mu);
  for (const double limit : {10.0, 100.0}) {
    SCOPED_TRACE(limit);
    for (auto& f : sc.model.fingers) f.max_normal_force = limit;
    const internal::CtrlTable table =
        internal::grip_targets(sc, pinch_rows(), MujocoSettings{}, {1.0, 1.0}, Vec2(0.0, -g));
    EXPECT_EQ(table.unheld_rows, 0u);
    EXPECT_GE(table.largest_normal_force, least - 1e-9);
    EXPECT_EQ(table.over_limit_rows, limit < least ? 3u : 0u);
  }
}

TEST(GripTargets, RowsWhoseContactsCannotSqueezeAreCounted) {
  const sim::Scenario sc = disk_hand(2);
  std::vector<sim::TrajectoryRow> rows = pinch_rows();
  for (auto& r : rows) r.contacts[1].u = 0.3;  // both on the same side
  const internal::CtrlTable table =
      internal::grip_targets(sc, rows, MujocoSettings{}, {1.0, 1.0}, Vec2::Zero());
  EXPECT_EQ(table.unheld_rows, 3u);
  EXPECT_EQ(table.largest_normal_force, 0.0);
  // A single finger touching cannot squeeze either.
  for (auto& r : rows) r.contacts[1].touching = false;
  EXPECT_EQ(
      internal::grip_targets(sc, rows, MujocoSettings{}, {1.0, 1.0}, Vec2::Zero()).unheld_rows, 3u);
}

TEST(GripTargets, MoreHoldersThanTheSqueezeTakesAreRefused) {
  const std::size_t n = internal::kMaxHolders + 1;
  const sim::Scenario sc = disk_hand(n);
  sim::TrajectoryRow r = row_at(0.5, n, {0, 0, 0});
  for (std::size_t i = 0; i < n; ++i) {
    r.contacts[i].touching = true;
    r.contacts[i].u = kTwoPi * static_cast<double>(i) / static_cast<double>(n);
  }
  try {
    internal::grip_targets(sc, {r, r, r}, MujocoSettings{}, {}, Vec2::Zero());
    ADD_FAILURE() << "seven holders were squeezed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "g.yaml: the MuJoCo export squeezes with at most 6 touching fingers, the row at t "
              "0.5 has 7");
  }
}

}  // namespace
}  // namespace fingergait::mjcf
