// Tests plan/src/search_regrasps.cpp through the search's move of a re-grasp then a roll, with
// re-grasps built by hand from the paper's grasp (fingers 1 and 2 on the ellipse, finger 3
// parked): putting finger 3 down where tests/support's three-finger grasp has it is recorded
// as one re-grasp stage of one gait, whose grasp of three the GLPK LP reference finds
// force-closure, its modes the pairs the LP finds force-closure; lifting a holder of the pair, or a
// gait to a contact out of reach, leads nowhere and says why. The memos of the contacts'
// geometry (epsilon_of, point_at, wrenches_at) give the values computed afresh, bit for bit,
// whatever the order of the calls, and ε is positive exactly where the LP finds force closure;
// under a cap, min(ε, cap) whatever caps came before. Every re-grasp Search::regrasps offers
// keeps the target at each lift and at its end, by ε computed afresh and the LP, its margin the
// least of them.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench.h"
#include "fingergait/plan/task.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/simulator.h"
#include "paper_task.h"
#include "search.h"
#include "support/lp_force_closure.h"
#include "support/test_paths.h"
#include "support/three_fingers_on_ellipse.h"

namespace fingergait::plan::internal {
namespace {

// A gait of finger f (0-based) to the contact u (its posture the engine's), or parking it.
sim::GaitPhase gait(int f, std::optional<double> u) {
  sim::GaitPhase g;
  g.finger = f;
  if (u) {
    g.target.u = *u;
    g.target.choose_phi3 = true;
    g.target.choose_elbow = true;
  } else {
    g.target.joints = std::array<double, 3>{-60.0 * kDeg, 130.0 * kDeg, 80.0 * kDeg};
  }
  g.duration = 0.5;
  g.lift = 0.3;
  g.samples = 10;
  return g;
}

struct Outcome {
  std::vector<Node> arrived;
  std::vector<Entry> pushed;
  std::string blocked;
};

Outcome regrasp_then_roll(const Task& task, Regrasp r) {
  Search search(task, PlanControl{});
  search.aim(0.0);
  Outcome out;
  search.regrasp_and_roll(
      start_node(task), RegraspThenRoll{std::move(r)}, out.blocked,
      [&](Node c) { out.arrived.push_back(std::move(c)); },
      [&](Entry e) { out.pushed.push_back(std::move(e)); });
  return out;
}

TEST(SearchRegrasps, PuttingAFingerDownIsOneStageOfOneGait) {
  const Task task = paper_task();
  Regrasp r;
  r.moves = {gait(2, test_support::kThreeFingersU3)};
  r.words = "place 3";
  const Outcome out = regrasp_then_roll(task, r);
  ASSERT_EQ(out.arrived.size(), 1u) << out.blocked;
  const Node& c = out.arrived[0];
  ASSERT_GE(c.phases.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<sim::GaitPhase>(c.phases[0]));
  EXPECT_TRUE(std::holds_alternative<sim::RollPhase>(c.phases[1]));
  EXPECT_EQ(c.gaits, 1);
  EXPECT_EQ(c.rolls, 1);
  ASSERT_EQ(c.stages.size(), 2u);
  const StageRecord& st = c.stages[0];
  EXPECT_EQ(st.kind, "regrasp");
  EXPECT_EQ(st.first_phase, 0);
  EXPECT_EQ(st.last_phase, 0);
  EXPECT_EQ(st.ended_by, "place 3");
  EXPECT_GT(st.min_epsilon, 0.0);
  EXPECT_GE(st.min_epsilon, c.min_epsilon);
  // The path: the start, after the re-grasp, after the roll.
  EXPECT_EQ(c.path.size(), 3u);
  // After the gait all three touch, force-closure by the LP.
  const sim::State& after = c.path[1]->state;
  ASSERT_EQ(sim::touching_fingers(after).size(), 3u);
  EXPECT_NEAR(after.contacts[2].u, test_support::kThreeFingersU3, 1e-9);
  std::vector<double> u;
  for (const sim::Contact& k : after.contacts) u.push_back(k.u);
  EXPECT_TRUE(test_support::lp_force_closure(grasp_map(*task.scenario.model.curve, u, 0.3)));
  // Its modes, the minimal force-closure subsets, by the LP: the pairs that hold, or else
  // the three.
  std::string modes;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j) {
      const std::vector<double> pair{u[i], u[j]};
      if (test_support::lp_force_closure(grasp_map(*task.scenario.model.curve, pair, 0.3)))
        modes += (modes.empty() ? "" : " ") + std::to_string(i + 1) + std::to_string(j + 1);
    }
  EXPECT_EQ(st.modes, modes.empty() ? "123" : modes);
}

TEST(SearchRegrasps, LiftingAHolderOfThePairLeadsNowhere) {
  const Task task = paper_task();
  Regrasp r;
  r.moves = {gait(0, std::nullopt)};
  r.words = "park 1";
  const Outcome out = regrasp_then_roll(task, r);
  EXPECT_TRUE(out.arrived.empty());
  EXPECT_TRUE(out.pushed.empty());
  EXPECT_NE(out.blocked.find("finger 1"), std::string::npos) << out.blocked;
}

TEST(SearchRegrasps, AGaitOutOfReachLeadsNowhere) {
  const Task task = paper_task();
  Regrasp r;
  r.moves = {gait(2, 4.0)};  // the bottom of the ellipse, behind finger 3's base
  r.words = "place 3";
  const Outcome out = regrasp_then_roll(task, r);
  EXPECT_TRUE(out.arrived.empty());
  EXPECT_TRUE(out.pushed.empty());
  EXPECT_NE(out.blocked.find("finger 3"), std::string::npos) << out.blocked;
}

TEST(SearchRegrasps, TheMemosGiveTheValuesComputedAfresh) {
  const Task task = paper_task();
  const Curve& curve = *task.scenario.model.curve;
  const double mu = task.scenario.model.mu;
  Search search(task, PlanControl{});
  // Grid contacts, met again and in other orders, and contacts off the grid.
  const std::vector<std::vector<double>> grasps = {{0.0, kPi},           {kPi, 0.0},
                                                   {0.0, kPi},           {0.5, 2.0, 4.0},
                                                   {0.5, 2.0, 4.0},      {4.0, 0.5, 2.0},
                                                   {0.1, 0.2},           {1.0, 1.0 + kPi, 3.0},
                                                   {0.3, 1.9, 3.3, 5.1}, {kPi / 2, 3 * kPi / 2},
                                                   {0.1, 0.2},           {0.0}};
  int force_closure_sets = 0;
  for (const std::vector<double>& u : grasps) {
    const std::vector<Wrench> w = grasp_map(curve, u, mu);
    const double fresh = u.size() < 2 ? 0.0 : epsilon_l1(w, curve.max_radius());
    EXPECT_EQ(search.epsilon_of(u), fresh);
    EXPECT_EQ(search.epsilon_of(u), fresh);  // from the memo
    if (u.size() >= 2) {
      EXPECT_EQ(search.epsilon_of(u) > 0.0, test_support::lp_force_closure(w));
      force_closure_sets += fresh > 0.0 ? 1 : 0;
    }
    for (const double x : u) {
      const Vec2 p = curve.point(x);
      EXPECT_EQ(search.point_at(x).x(), p.x());
      EXPECT_EQ(search.point_at(x).y(), p.y());
      const EdgeWrenches e = edge_wrenches(curve, x, mu);
      EXPECT_EQ(search.wrenches_at(x).plus, e.plus);
      EXPECT_EQ(search.wrenches_at(x).minus, e.minus);
    }
  }
  // Both verdicts occur: the antipodal pair and the three-finger grasps hold, the close pair
  // does not.
  EXPECT_GT(force_closure_sets, 0);
  EXPECT_EQ(search.epsilon_of(std::array{0.1, 0.2}), 0.0);
}

// epsilon_of with a cap is min(ε, cap), bit for bit, whichever caps the memo met before: a
// value found under a low cap is only a lower bound, and a higher cap asks again.
TEST(SearchRegrasps, TheEpsilonMemoUnderACapIsTheLesserOfEpsilonAndTheCap) {
  const Task task = paper_task();
  const Curve& curve = *task.scenario.model.curve;
  const double mu = task.scenario.model.mu;
  const std::vector<std::vector<double>> grasps = {
      {0.0, kPi}, {0.5, 2.0, 4.0}, {0.3, 1.9, 3.3, 5.1}, {1.0, 1.0 + kPi, 3.0}, {0.1, 0.2}};
  for (const std::vector<double>& u : grasps) {
    const double eps = epsilon_l1(grasp_map(curve, u, mu), curve.max_radius());
    // Caps below ε, at it and above it, met rising, falling and mixed, each from a fresh memo.
    const std::vector<std::vector<double>> orders = {{0.25 * eps, 0.5 * eps, eps, 2.0 * eps, kInf},
                                                     {kInf, 2.0 * eps, eps, 0.5 * eps, 0.25 * eps},
                                                     {0.5 * eps, kInf, 0.25 * eps, 2.0 * eps, eps}};
    for (const std::vector<double>& caps : orders) {
      Search search(task, PlanControl{});
      for (const double cap : caps) {
        if (!(cap > 0.0)) continue;  // the non-force-closure pair: ε = 0
        EXPECT_EQ(search.epsilon_of(u, cap), std::min(eps, cap)) << "cap " << cap;
        EXPECT_EQ(search.epsilon_of(u, cap), std::min(eps, cap)) << "cap " << cap << " again";
      }
      EXPECT_EQ(search.epsilon_of(u), eps);
    }
  }
}

// Every re-grasp regrasps offers keeps the target: each grasp left holding while a finger
// moves, and the grasp at the end, force-closure by the GLPK LP with ε ≥ target, computed
// here afresh from the steps; its margin the least of those ε (to rounding: the search takes
// the end's ε from its holders' where the end holds them, the hull of more wrenches holding the
// hull of fewer); no finger moved twice but a helper parked again. From the paper's grasp and
// from a chosen grasp of two of the five fingers of a hidden task.
void expect_regrasps_keep_the_target(const Task& task, const sim::State& state, double target) {
  const Curve& curve = *task.scenario.model.curve;
  const double mu = task.scenario.model.mu;
  Search search(task, PlanControl{});
  search.aim(target);
  Node n;
  n.state = state;
  const RegraspOptions options = search.regrasps(n);
  ASSERT_GT(options.size(), 0u);
  const auto eps = [&](const std::vector<std::optional<double>>& at) {
    std::vector<double> u;
    for (const auto& x : at)
      if (x) u.push_back(*x);
    const std::vector<Wrench> w = grasp_map(curve, u, mu);
    const double e = u.size() < 2 ? 0.0 : epsilon_l1(w, curve.max_radius());
    EXPECT_EQ(e > 0.0, u.size() >= 2 && test_support::lp_force_closure(w));
    return e;
  };
  double previous = kInf;
  for (std::size_t k = 0; k < options.size(); ++k) {
    std::vector<std::optional<double>> at;
    for (const sim::Contact& c : state.contacts)
      at.push_back(c.touching ? std::optional<double>(c.u) : std::nullopt);
    double least = kInf;
    std::vector<int> moved(at.size(), 0);
    for (const RegraspStep& st : options.steps_of(k)) {
      const auto f = static_cast<std::size_t>(st.finger);
      if (at[f]) {
        std::vector<std::optional<double>> holders = at;
        holders[f].reset();
        const double hold = eps(holders);
        EXPECT_GT(hold, 0.0);
        EXPECT_GE(hold, target);
        least = std::min(least, hold);
      }
      ++moved[f];
      at[f] = st.kind == RegraspStep::Kind::park ? std::nullopt : std::optional<double>(st.u);
    }
    for (const int m : moved) EXPECT_LE(m, 2);
    const double end = eps(at);
    EXPECT_GT(end, 0.0);
    EXPECT_GE(end, target);
    least = std::min(least, end);
    const double margin = options.list[k].margin;
    EXPECT_NEAR(margin, least, 1e-12 * least) << "option " << k;
    EXPECT_LE(margin, previous);  // ranked by margin
    previous = margin;
  }
}

TEST(SearchRegrasps, EveryReGraspOfferedKeepsTheTarget) {
  const Task task = paper_task();
  expect_regrasps_keep_the_target(task, start_node(task)->state, 0.03);
}

TEST(SearchRegrasps, EveryReGraspOfferedToFiveFingersKeepsTheTarget) {
  const Task task = load_task(std::string(FINGERGAIT_SOURCE_DIR) +
                              "/tests/plan/hidden/superellipse_five_fingers_180.yaml");
  Search search(task, PlanControl{});
  const std::vector<Root> roots = search.initial_grasps();
  ASSERT_FALSE(roots.empty());
  expect_regrasps_keep_the_target(task, roots.front().state, 0.1);
}

}  // namespace
}  // namespace fingergait::plan::internal
