// Tests plan/src/search_rolls.cpp through the search's moves: the roll toward the goal from a
// grasp (Search::roll_from) comes to rest (until: end), its rotation an angle the scenario file
// writes exactly, and every row of it replayed by the simulator from the same state keeps the
// margin target: force-closure by the GLPK LP reference, ε ≥ target, no elbow near straight.
// A target above the grasp's own ε leaves no roll. The look-ahead's memos kept per state
// (Search::look_from) change what is computed, not what is found.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/wrench.h"
#include "fingergait/plan/task.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/simulator.h"
#include "paper_task.h"
#include "search.h"
#include "support/lp_force_closure.h"
#include "support/test_paths.h"

namespace fingergait::plan::internal {
namespace {

std::vector<Node> roll_at(const Task& task, double target) {
  Search search(task, PlanControl{});
  search.aim(target);
  std::vector<Node> arrived;
  std::string blocked;
  search.regrasp_and_roll(
      start_node(task), RegraspThenRoll{Regrasp{}}, blocked,
      [&](Node c) { arrived.push_back(std::move(c)); }, [](const Entry&) {});
  return arrived;
}

TEST(SearchRolls, TheRollTowardTheGoalKeepsTheTargetAtEveryRowOfItsReplay) {
  const Task task = paper_task();
  const double target = 0.03;
  const std::vector<Node> arrived = roll_at(task, target);
  ASSERT_EQ(arrived.size(), 1u);
  const Node& c = arrived[0];
  ASSERT_EQ(c.phases.size(), 1u);
  const sim::RollPhase roll = std::get<sim::RollPhase>(c.phases[0]);
  EXPECT_EQ(roll.until, sim::RollPhase::Until::end);
  EXPECT_EQ(roll.rotation, (roll.rotation / kDeg) * kDeg);  // a file angle
  EXPECT_GT(roll.rotation, 0.0);                            // toward +120°
  EXPECT_LE(roll.rotation, 120.0 * kDeg);
  EXPECT_EQ(roll.duration, std::max(0.5, roll.rotation / (24.0 * kDeg)));
  EXPECT_EQ(roll.center, task.scenario.initial_pose.p);
  ASSERT_EQ(c.stages.size(), 1u);
  EXPECT_EQ(c.stages[0].kind, "roll");
  EXPECT_GE(c.min_epsilon, target);

  // The plan so far, replayed: it completes, and every row keeps the target.
  sim::Scenario replay = task.scenario;
  replay.phases = c.phases;
  const sim::RunResult run = sim::run_scenario(replay);
  ASSERT_FALSE(run.failure) << run.failure->what();
  const sim::Model& m = task.scenario.model;
  for (const sim::TrajectoryRow& r : run.trajectory.rows) {
    std::vector<double> u;
    for (std::size_t i = 0; i < r.contacts.size(); ++i) {
      if (!r.contacts[i].touching) continue;
      u.push_back(r.contacts[i].u);
      EXPECT_GE(std::abs(std::sin(r.q[i][1])), 0.02) << "t " << r.t;
    }
    EXPECT_TRUE(test_support::lp_force_closure(grasp_map(*m.curve, u, m.mu))) << "t " << r.t;
    EXPECT_GE(r.epsilon, target) << "t " << r.t;
  }
  EXPECT_NEAR(run.final_state.X_WO.theta, c.state.X_WO.theta, 1e-9);
}

TEST(SearchRolls, ATargetAboveTheGraspsMarginLeavesNoRoll) {
  const Task task = paper_task();
  const double eps = start_node(task)->min_epsilon;
  ASSERT_GT(eps, 0.0);
  EXPECT_TRUE(roll_at(task, eps * 1.01).empty());
}

// The five-finger superellipse turned 180° of tests/plan/hidden: its searches at several
// margin targets expand the same states. With one state's memo kept the look-ahead computes
// its rolls again for each; with the default, once; the plan is the same.
TEST(SearchRolls, TheLookAheadsMemosPerStateChangeNothingButTheWork) {
  const Task task = load_task(std::string(FINGERGAIT_SOURCE_DIR) +
                              "/tests/plan/hidden/superellipse_five_fingers_180.yaml");
  PlannerTuning one;
  one.look_ahead_states = 1;
  const PlanResult a = Search(task, PlanControl{}).run();
  const PlanResult b = Search(task, PlanControl{}, one).run();
  ASSERT_TRUE(a.found);
  ASSERT_TRUE(b.found);
  EXPECT_EQ(record::scenario_to_yaml(a.scenario), record::scenario_to_yaml(b.scenario));
  EXPECT_EQ(a.stats.simulated_rows, b.stats.simulated_rows);
  EXPECT_EQ(a.stats.min_epsilon, b.stats.min_epsilon);
  EXPECT_LT(a.stats.look_ahead_steps, b.stats.look_ahead_steps);
}

}  // namespace
}  // namespace fingergait::plan::internal
