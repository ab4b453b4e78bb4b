// Tests plan/src/search.cpp on its own: the checks before any search (an initial grasp that is
// not force-closure, one that holds only above mu / planner.mu_margin, one that cannot carry
// the load), each a no-plan result whose partial plan is the roll toward the goal; the
// bookkeeping of waypoints and modes; and the entries a roll after a re-grasp leaves on the
// open list, their estimates computed by hand from the tuning's defaults. The critical μ of a
// message is found by bisection on the GLPK LP reference.
#include "search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"
#include "fingergait/plan/task.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/simulator.h"
#include "paper_task.h"
#include "support/lp_force_closure.h"
#include "support/test_paths.h"

namespace fingergait::plan::internal {
namespace {

// The partial plan of a search that cannot start: the initial grasp held still for half a
// second (a roll of nothing about the initial pose, to its end: at rest, never until an
// event).
void expect_the_grasp_held_still(const Task& task, const PlanResult& r) {
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.stats.stages, 0);
  EXPECT_EQ(r.stats.rotation, 0.0);
  ASSERT_EQ(r.scenario.phases.size(), 1u);
  const auto* roll = std::get_if<sim::RollPhase>(&r.scenario.phases[0]);
  ASSERT_NE(roll, nullptr);
  EXPECT_EQ(roll->rotation, 0.0);
  EXPECT_EQ(roll->translation, Vec2::Zero());
  EXPECT_EQ(roll->duration, 0.5);
  EXPECT_EQ(roll->until, sim::RollPhase::Until::end);
  EXPECT_EQ(roll->center, task.scenario.initial_pose.p);
}

TEST(Search, TheTasksGraspStarts) {
  const Task task = paper_task();
  Search search(task, PlanControl{});
  EXPECT_FALSE(search.start().has_value());
}

TEST(Search, AnInitialGraspOfOneFingerHasNoPlan) {
  Task task = paper_task();
  task.scenario.initial[1] = sim::FingerPlacement{};
  task.scenario.initial[1].joints = std::array<double, 3>{0.0, 0.0, 0.0};
  Search search(task, PlanControl{});
  const std::optional<PlanResult> none = search.start();
  ASSERT_TRUE(none.has_value());
  const std::string& why = none->stats.blocked_by;
  EXPECT_EQ(why.rfind("the initial grasp ", 0), 0u) << why;
  EXPECT_TRUE(why.ends_with(" is not force-closure with mu = 0.3")) << why;
  expect_the_grasp_held_still(task, *none);
}

TEST(Search, AGraspThatHoldsOnlyAboveMuOverTheMarginHasNoPlan) {
  Task task = paper_task();
  task.planner.mu_margin = 10.0;
  // The grasp's critical μ: the least at which the LP finds it force-closure.
  const sim::State s = sim::initial_state(task.scenario);
  std::vector<double> u;
  for (const int f : sim::touching_fingers(s))
    u.push_back(s.contacts[static_cast<std::size_t>(f)].u);
  const auto fc_at = [&](double mu) {
    return test_support::lp_force_closure(grasp_map(*task.scenario.model.curve, u, mu));
  };
  ASSERT_TRUE(fc_at(0.3));
  double lo = 0.0, hi = 0.3;
  for (int k = 0; k < 50; ++k) (fc_at(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  ASSERT_GT(hi, 0.03);  // above mu / mu_margin: refused
  Search search(task, PlanControl{});
  const std::optional<PlanResult> none = search.start();
  ASSERT_TRUE(none.has_value());
  EXPECT_EQ(none->stats.blocked_by,
            "the initial grasp is force-closure only for mu > " + format_significant(hi, 4) +
                ", above mu / planner.mu_margin = 0.03 (a mu_margin below " +
                format_significant(0.3 / hi, 4) + " or another initial grasp may help)");
  expect_the_grasp_held_still(task, *none);
  // Within the margin it starts.
  task.planner.mu_margin = 0.9 * 0.3 / hi;
  Search within(task, PlanControl{});
  EXPECT_FALSE(within.start().has_value());
}

TEST(Search, AGraspThatCannotCarryTheLoadHasNoPlan) {
  Task task = paper_task();
  sim::Load gravity;
  gravity.gravity = Vec2(0.0, -9.81);
  gravity.mass = 1.0;
  task.scenario.model.loads = {gravity};
  // Two fingers of at most 0.5 N each cannot hold 9.81 N.
  for (auto& f : task.scenario.model.fingers) f.max_normal_force = 0.5;
  Search search(task, PlanControl{});
  const std::optional<PlanResult> none = search.start();
  ASSERT_TRUE(none.has_value());
  EXPECT_EQ(none->stats.blocked_by.rfind("the initial grasp cannot carry the load: ", 0), 0u)
      << none->stats.blocked_by;
}

TEST(Search, WaypointsAndModes) {
  const Task task = paper_task();
  Node n;
  n.state = sim::initial_state(task.scenario);
  n.rotation = 0.5;
  n.phases.resize(3);
  n.stages.resize(2);
  mark(n);
  mark(n);
  ASSERT_EQ(n.path.size(), 2u);
  EXPECT_EQ(n.path[1]->phases, 3u);
  EXPECT_EQ(n.path[1]->stages, 2u);
  EXPECT_EQ(n.path[1]->rotation, 0.5);
  EXPECT_EQ(n.path[1]->state.q, n.state.q);
  // Fingers 1 and 2 touch, in force closure by the LP: the one mode of two contacts.
  std::vector<double> u{n.state.contacts[0].u, n.state.contacts[1].u};
  ASSERT_TRUE(test_support::lp_force_closure(grasp_map(*task.scenario.model.curve, u, 0.3)));
  EXPECT_FALSE(n.state.contacts[2].touching);
  EXPECT_EQ(modes_of(task.scenario.model, n.state), "12");
}

// The roll straight after the root's (empty) re-grasp: its cuts at 0.7 and 0.45 of the
// progress reached and its other rolling weights go to the open list, estimated as the stages
// so far (none), one more for the roll, and 2 · (120° − rolled) / 24° for the rest.
TEST(Search, ARollAfterARegraspLeavesItsCutsAndReweightsOnTheOpenList) {
  const Task task = paper_task();
  Search search(task, PlanControl{});
  search.aim(0.0);
  const std::shared_ptr<Node> root = start_node(task);
  std::vector<Node> arrived;
  std::vector<Entry> pushed;
  std::string blocked;
  search.regrasp_and_roll(
      root, RegraspThenRoll{Regrasp{}}, blocked, [&](Node c) { arrived.push_back(std::move(c)); },
      [&](Entry e) { pushed.push_back(std::move(e)); });
  ASSERT_EQ(arrived.size(), 1u);
  const double reached = arrived[0].progress;
  ASSERT_GT(std::abs(reached), 3.0 * kDeg / 0.45);
  const auto rest = [](double rolled) {
    return 2.0 * std::max(0.0, 120.0 * kDeg - std::abs(rolled)) / (24.0 * kDeg);
  };
  std::vector<double> cuts, weights;
  for (const Entry& e : pushed) {
    EXPECT_EQ(e.from->phases.size(), 0u);  // from the node before the roll
    EXPECT_EQ(e.margin, root->min_epsilon);
    if (const auto* c = std::get_if<CutRoll>(&e.move)) {
      cuts.push_back(c->progress / reached);
      EXPECT_EQ(c->weight, 0.0);
      EXPECT_NEAR(e.f, 1.0 + rest(c->progress), 1e-9);
    } else if (const auto* w = std::get_if<Reweight>(&e.move)) {
      weights.push_back(w->weight);
      EXPECT_GE(e.f, 2.0);  // a roll and its reweighting's cost, at least
      EXPECT_LE(e.f, 2.0 + rest(0.0));
    } else {
      ADD_FAILURE() << "a move of another kind: " << e.move.index();
    }
  }
  ASSERT_EQ(cuts.size(), 2u);
  EXPECT_NEAR(cuts[0], 0.7, 1e-9);
  EXPECT_NEAR(cuts[1], 0.45, 1e-9);
  for (const double w : weights) EXPECT_TRUE(w == 1.0 || w == 10.0) << w;
  EXPECT_TRUE(blocked.empty()) << blocked;
}

}  // namespace
}  // namespace fingergait::plan::internal
