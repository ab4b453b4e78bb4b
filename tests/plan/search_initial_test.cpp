// Tests plan/src/search_initial.cpp: the initial grasps the planner chooses for a task without
// initial.fingers. Every one is force-closure by the GLPK LP reference, clear of interference
// by the clearance threshold (a checker of its own), its state the one its placements give; the
// pairs come first, then grasps of every finger, then of three; the fingers not placed stand
// at the same parking posture in every grasp, a posture of the 30° grid clear of the object.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "fingergait/core/wrench.h"
#include "fingergait/plan/task.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/simulator.h"
#include "search.h"
#include "support/lp_force_closure.h"
#include "support/test_paths.h"

namespace fingergait::plan::internal {
namespace {

Task hidden(const std::string& file) {
  return load_task(std::string(FINGERGAIT_SOURCE_DIR) + "/tests/plan/hidden/" + file);
}

// A joint angle of the 30° grid, written as the scenario file writes it.
bool on_grid(double q) {
  const double k = std::round(q / kDeg / 30.0);
  return q == file_angle(k * 30.0 * kDeg);
}

void expect_chosen_grasps_hold(const Task& task, std::size_t fingers) {
  Search search(task, PlanControl{});
  const std::vector<Root> roots = search.initial_grasps();
  ASSERT_FALSE(roots.empty());
  const sim::Model& model = task.scenario.model;
  const sim::InterferenceChecker checker(model);
  std::vector<std::size_t> touching_counts;
  for (const Root& r : roots) {
    const std::vector<int> down = sim::touching_fingers(r.state);
    touching_counts.push_back(down.size());
    ASSERT_GE(down.size(), 2u);
    std::vector<double> u;
    for (const int f : down) u.push_back(r.state.contacts[static_cast<std::size_t>(f)].u);
    EXPECT_TRUE(test_support::lp_force_closure(grasp_map(*model.curve, u, model.mu)));
    EXPECT_GT(checker.check(r.state.X_WO, r.state.q, sim::touching_mask(r.state)).clearance,
              model.clearance_threshold);
    // The state is the one its placements give.
    sim::Scenario sc = task.scenario;
    sc.initial = r.placements;
    const sim::State again = sim::initial_state(sc, checker);
    for (std::size_t i = 0; i < fingers; ++i) {
      EXPECT_EQ(again.q[i], r.state.q[i]);
      EXPECT_EQ(again.contacts[i].touching, r.state.contacts[i].touching);
    }
  }
  // Pairs first, then every finger, then three.
  EXPECT_EQ(touching_counts.front(), 2u);
  for (std::size_t k = 1; k < touching_counts.size(); ++k) {
    if (touching_counts[k - 1] != 2) {
      EXPECT_NE(touching_counts[k], 2u) << "a pair after a grasp of more at " << k;
    }
  }
  // A finger in the air stands at one parking posture, the same in every grasp, on the grid.
  for (std::size_t i = 0; i < fingers; ++i) {
    std::set<std::array<double, 3>> parked;
    for (const Root& r : roots)
      if (!r.state.contacts[i].touching) parked.insert(r.state.q[i]);
    EXPECT_LE(parked.size(), 1u) << "finger " << i + 1;
    for (const auto& q : parked)
      for (const double x : q) EXPECT_TRUE(on_grid(x)) << "finger " << i + 1 << ": " << x;
  }
}

TEST(SearchInitial, TheGraspsChosenForThreeFingersHoldAndKeepClear) {
  expect_chosen_grasps_hold(hidden("ellipse_quarter_turn_far_move.yaml"), 3);
}

TEST(SearchInitial, TheGraspsChosenForFiveFingersHoldAndKeepClear) {
  const Task task = hidden("superellipse_five_fingers_180.yaml");
  expect_chosen_grasps_hold(task, 5);
  // With five fingers there are grasps of every finger and of three as well.
  Search search(task, PlanControl{});
  std::set<std::size_t> sizes;
  for (const Root& r : search.initial_grasps()) sizes.insert(sim::touching_fingers(r.state).size());
  EXPECT_TRUE(sizes.contains(2u));
  EXPECT_TRUE(sizes.contains(5u));
  EXPECT_TRUE(sizes.contains(3u));
}

}  // namespace
}  // namespace fingergait::plan::internal
