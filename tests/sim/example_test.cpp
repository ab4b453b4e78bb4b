// Tests scenarios/ellipse_rotate_120.yaml against the contract of the paper's section 7.3:
// 120° in 5 rolls and 4 gaiting stages, force closure with an FC-2 mode at every row,
// every lift in a gait transition region, nothing interfering, residual below 1e-8.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>

#include "fingergait/core/curve.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "support/test_paths.h"

namespace fingergait::sim {
namespace {

using record::load_scenario;

Scenario example() {
  const auto file =
      std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/ellipse_rotate_120.yaml";
  return load_scenario(file.lexically_normal().string());
}

int fc2_modes(const TrajectoryRow& row) {
  int pairs = 0;
  for (const ContactMask m : row.modes) pairs += std::popcount(m) == 2;
  return pairs;
}

TEST(Example, EllipseRotate120MeetsTheContract) {
  const Scenario sc = example();
  EXPECT_EQ(sc.model.curve->spec(), "ellipse:4,2.5");
  EXPECT_EQ(sc.model.mu, 0.3);
  ASSERT_EQ(sc.model.fingers.size(), 3u);
  for (const FingerModel& f : sc.model.fingers) EXPECT_EQ(f.tip_radius, 0.7);

  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  const Trajectory& tr = res.trajectory;

  // 120° from the initial orientation.
  EXPECT_NEAR(res.final_state.X_WO.theta - sc.initial_pose.theta, kTwoPi / 3, 1e-7);

  // 5 rolling stages and 4 gaiting stages, alternating; every roll runs to its commanded end.
  int rolls = 0, stages = 0;
  PhaseKind previous = PhaseKind::gait;
  for (const PhaseRecord& p : tr.phases) {
    if (p.kind == PhaseKind::roll) ++rolls;
    if (p.kind == PhaseKind::gait && previous == PhaseKind::roll) ++stages;
    previous = p.kind;
  }
  EXPECT_EQ(rolls, 5);
  EXPECT_EQ(stages, 4);
  EXPECT_EQ(tr.phases.front().kind, PhaseKind::roll);
  EXPECT_EQ(tr.phases.back().kind, PhaseKind::roll);
  for (const Event& e : tr.events) {
    if (tr.phases[static_cast<std::size_t>(e.phase)].kind == PhaseKind::roll) {
      EXPECT_EQ(to_string(e), "end") << "phase " << e.phase << " at t = " << e.t;
    }
  }

  // Every grasp force-closure with an FC-2 mode; nothing interferes; the residual is small.
  for (const TrajectoryRow& r : tr.rows) {
    ASSERT_TRUE(r.fc) << "t = " << r.t;
    ASSERT_GE(fc2_modes(r), 1) << "t = " << r.t;
    ASSERT_GT(r.epsilon, 0.0);
    ASSERT_GT(r.clearance, 0.0) << "t = " << r.t;
    if (r.kind == PhaseKind::roll) {
      ASSERT_GE(r.clearance, sc.model.clearance_threshold * (1 - 1e-6)) << "t = " << r.t;
    }
  }
  EXPECT_LT(tr.max_residual, 1e-8);

  // Every lift of a finger in contact happens in a gait transition region: just before
  // it, the grasp has two FC-2 modes, so one survives the lift.
  int lifts = 0;
  for (std::size_t k = 1; k < tr.rows.size(); ++k) {
    const TrajectoryRow& before = tr.rows[k - 1];
    const TrajectoryRow& now = tr.rows[k];
    if (now.kind != PhaseKind::gait || now.phase == before.phase) continue;
    const auto& gait = tr.phases[static_cast<std::size_t>(now.phase)];
    if (!before.contacts[static_cast<std::size_t>(gait.finger)].touching) continue;
    ++lifts;
    EXPECT_GE(fc2_modes(before), 2) << "lift of finger " << gait.finger + 1 << " at t = " << now.t;
  }
  EXPECT_EQ(lifts, 8);  // per stage: the repositioned finger and the helper
}

// Self-interference is checked by default, and the example keeps clear of it. The example's
// previous initial grasp (finger 2 at u = 4.974, link 3 at 129.5°, elbow +1, before the
// example was re-derived) rolled at least joint speed curls finger 2 onto its own link 2:
// with the check off a 48° roll passes through it (the pair at clearance 0 on many rows);
// with it on, as by default, the roll stops at the clearance threshold of that pair before
// the first such row, and the run fails there.
// The example with that grasp, and a 48° roll of it alone.
Scenario curling_example() {
  Scenario sc = example();
  sc.initial[1].u = 4.974188368183839;
  sc.initial[1].phi3 = 129.507002 * kDeg;
  sc.initial[1].elbow = 1;
  RollPhase roll;
  roll.rotation = 48.0 * kDeg;
  roll.duration = 2.0;
  sc.phases = {roll};
  return sc;
}

TEST(Example, SelfInterferenceIsCaughtByDefault) {
  const Scenario sc = curling_example();
  EXPECT_TRUE(sc.model.self_interference);
  Scenario off = sc;
  set_self_interference(off.model, false);
  const RunResult free = run_scenario(off);
  ASSERT_FALSE(free.failure) << free.failure->what();
  const InterferenceChecker checker(sc.model);
  int crossing = 0;
  double first_crossing = -1.0;
  for (const TrajectoryRow& r : free.trajectory.rows) {
    std::vector<bool> touching;
    for (const Contact& c : r.contacts) touching.push_back(c.touching);
    const ClearanceReport c = checker.check(r.X_WO, r.q, touching);
    if (c.clearance == 0.0 && to_string(c.closest) == "finger 2 tip / finger 2 link 2") {
      if (crossing++ == 0) first_crossing = r.t;
    }
  }
  EXPECT_GT(crossing, 5);

  const RunResult caught = run_scenario(sc);
  ASSERT_TRUE(caught.failure);
  EXPECT_EQ(caught.failure->kind(), FailureKind::interference);
  EXPECT_NE(std::string(caught.failure->what()).find("clearance finger 2 tip / finger 2 link 2"),
            std::string::npos)
      << caught.failure->what();
  EXPECT_LT(caught.failure->t(), first_crossing);
  EXPECT_NEAR(caught.trajectory.rows.back().clearance, sc.model.clearance_threshold, 1e-4);
}

// The fold limit alone (the self pairs off, each finger's fold limit kept): the same curl of
// finger 2 bends its joint 3 past 150° without it, and with it the roll stops where |q_3|
// reaches 150°, as at a joint limit.
TEST(Example, TheFoldLimitStopsARollThatCurlsAFinger) {
  const Scenario sc = curling_example();
  Scenario free = sc;
  set_self_interference(free.model, false);
  const RunResult curled = run_scenario(free);
  ASSERT_FALSE(curled.failure) << curled.failure->what();
  double most = 0.0;
  for (const TrajectoryRow& r : curled.trajectory.rows) most = std::max(most, std::fabs(r.q[1][2]));
  EXPECT_GT(most, kFoldLimit + 0.02)
      << "without the fold limit joint 3 bends past 150° (to 152.7°)";

  Scenario fold = sc;
  fold.model.self_interference = false;  // the self pairs off, the fold limits kept
  ASSERT_TRUE(fold.model.fingers[1].fold_limit);
  std::get<RollPhase>(fold.phases[0]).until = RollPhase::Until::event;
  const RunResult stopped = run_scenario(fold);
  ASSERT_FALSE(stopped.failure) << stopped.failure->what();
  const Trajectory& tr = stopped.trajectory;
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_EQ(to_string(tr.events[0]), "joint_limit: finger 2 joint 3");
  EXPECT_NEAR(std::fabs(tr.rows.back().q[1][2]), kFoldLimit, 1e-8);
  for (const TrajectoryRow& r : tr.rows) EXPECT_LE(std::fabs(r.q[1][2]), kFoldLimit + 1e-8);
  EXPECT_LT(tr.rows.back().X_WO.theta - tr.rows.front().X_WO.theta, 48.0 * kDeg);
}

}  // namespace
}  // namespace fingergait::sim
