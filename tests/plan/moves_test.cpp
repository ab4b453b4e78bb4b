// Tests plan/src/moves.h: the open list's order (Later), and a move taken alone from a known
// node (a CutRoll from the paper's initial grasp).
#include "moves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/types.h"
#include "fingergait/core/wrench.h"
#include "fingergait/plan/task.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/simulator.h"
#include "paper_task.h"
#include "search.h"
#include "support/lp_force_closure.h"
#include "support/test_paths.h"

namespace fingergait::plan::internal {
namespace {

Entry entry(double f, double margin, long order) {
  return Entry{f, margin, order, 0, nullptr, Expand{}};
}

TEST(Later, TakesTheFewestStagesThenTheLargerMarginThenTheEarlier) {
  Open open;
  open.push(entry(3.0, 0.1, 0));
  open.push(entry(2.0, 0.05, 1));
  open.push(entry(2.0, 0.1, 2));
  open.push(entry(2.0, 0.1, 3));
  open.push(entry(1.5, 0.0, 4));
  std::vector<long> taken;
  for (; !open.empty(); open.pop()) taken.push_back(open.top().order);
  EXPECT_EQ(taken, (std::vector<long>{4, 2, 3, 1, 0}));
}

TEST(Later, IsAStrictOrder) {
  const Later later;
  const Entry a = entry(2.0, 0.1, 7);
  EXPECT_FALSE(later(a, a));
  EXPECT_TRUE(later(entry(2.0, 0.1, 8), a));
  EXPECT_FALSE(later(a, entry(2.0, 0.1, 8)));
}

TEST(CutRoll, RollsTheNodeByExactlyItsRotation) {
  const Task task = paper_task();
  Search search(task, PlanControl{});
  search.aim(0.0);
  const std::shared_ptr<Node> from = start_node(task);
  std::vector<Node> arrived;
  search.cut(*from, CutRoll{10.0 * kDeg, 0.0}, [&](Node n) { arrived.push_back(std::move(n)); });
  ASSERT_EQ(arrived.size(), 1u);
  const Node& c = arrived[0];
  // One roll to its end, recorded as one stage, the object turned by the cut's rotation.
  ASSERT_EQ(c.phases.size(), 1u);
  const auto* roll = std::get_if<sim::RollPhase>(&c.phases[0]);
  ASSERT_NE(roll, nullptr);
  EXPECT_EQ(roll->until, sim::RollPhase::Until::end);
  EXPECT_NEAR(roll->rotation, 10.0 * kDeg, 1e-15);
  ASSERT_EQ(c.stages.size(), 1u);
  EXPECT_EQ(c.stages[0].kind, "roll");
  EXPECT_EQ(c.stages[0].ended_by, "end");
  EXPECT_EQ(c.rolls, 1);
  EXPECT_NEAR(c.rotation, 10.0 * kDeg, 1e-6);
  EXPECT_NEAR(c.state.X_WO.theta - from->state.X_WO.theta, 10.0 * kDeg, 1e-6);
  EXPECT_LE(c.min_epsilon, from->min_epsilon);
  EXPECT_EQ(c.path.size(), 2u);  // the start and the node after the roll
}

TEST(CutRoll, ShorterThanHalfADegreeLeadsNowhere) {
  const Task task = paper_task();
  Search search(task, PlanControl{});
  search.aim(0.0);
  const std::shared_ptr<Node> from = start_node(task);
  int arrived = 0;
  search.cut(*from, CutRoll{0.4 * kDeg, 0.0}, [&](const Node&) { ++arrived; });
  EXPECT_EQ(arrived, 0);
}

// The initial grasps chosen for a task without one include grasps of three fingers, the
// others parked: each force-closure by the LP reference, every body clear, ε at least the
// task's floor; at μ 0.1 on the disk of three fingers.
TEST(InitialGrasps, IncludeGraspsOfThreeFingers) {
  Task task = load_task(
      (std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/tasks/disk_three_fingers_90.yaml")
          .string());
  task.initial_given = false;
  task.scenario.initial.clear();
  task.scenario.model.mu = 0.1;
  Search search(task, PlanControl{});
  const std::vector<Root> roots = search.initial_grasps();
  const sim::Model& m = task.scenario.model;
  int triples = 0;
  for (const Root& r : roots) {
    const std::vector<int> down = sim::touching_fingers(r.state);
    if (down.size() != 3 || r.extra_stages != 0.0) continue;  // pairs, every finger (its cost)
    ++triples;
    std::vector<double> u;
    for (const int f : down) u.push_back(r.state.contacts[static_cast<std::size_t>(f)].u);
    EXPECT_TRUE(test_support::lp_force_closure(grasp_map(*m.curve, u, m.mu)));
    const sim::InterferenceChecker checker(m);
    EXPECT_GT(checker.check(r.state.X_WO, r.state.q, sim::touching_mask(r.state)).clearance,
              m.clearance_threshold);
  }
  EXPECT_GE(triples, 1);
}

// The search at one target gives the same plan and spends the same rows whether it runs in
// one turn or in many short ones (Search::schedule relies on it).
TEST(Advance, TheMovesDoNotDependOnWhereTurnsEnd) {
  Task task = paper_task();
  task.goal.rotation = -120.0 * kDeg;
  const auto run_in_turns = [&](long step) {
    Search search(task, PlanControl{});
    EXPECT_FALSE(search.start().has_value());
    Frontier f(0.03);
    Node furthest;
    std::string blocked;
    int turns = 0;
    for (long until = step; f.open_ended() && turns < 10000; until += step, ++turns)
      search.advance(f, until, furthest, blocked);
    return std::make_pair(std::move(f), turns);
  };
  const auto [whole, one] = run_in_turns(10000000);
  const auto [pieces, many] = run_in_turns(300);
  EXPECT_EQ(one, 1);
  EXPECT_GT(many, 10);
  ASSERT_TRUE(whole.plan.has_value());
  ASSERT_TRUE(pieces.plan.has_value());
  EXPECT_EQ(pieces.spent, whole.spent);
  EXPECT_EQ(pieces.plan->phases.size(), whole.plan->phases.size());
  EXPECT_EQ(pieces.plan->stages.size(), whole.plan->stages.size());
  EXPECT_EQ(pieces.plan->rotation, whole.plan->rotation);
  EXPECT_EQ(pieces.plan->min_epsilon, whole.plan->min_epsilon);
  EXPECT_EQ(pieces.plan->state.X_WO.p, whole.plan->state.X_WO.p);
  EXPECT_EQ(pieces.plan->state.q, whole.plan->state.q);
}

}  // namespace
}  // namespace fingergait::plan::internal
