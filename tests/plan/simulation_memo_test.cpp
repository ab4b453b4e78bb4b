// Tests plan/src/simulation_memo.cpp: its key tells apart every field of the state and of each
// kind of phase; it keeps the newest simulations up to its bound of rows; its rows keep what
// the search reads; and a search plans the same, bit for bit, with the memo as without it,
// counting the repeats' rows in its budget as it would count them simulated.
#include "simulation_memo.h"

#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "fingergait/plan/task.h"
#include "fingergait/record/scenario_yaml.h"
#include "search.h"
#include "support/test_paths.h"

namespace fingergait::plan::internal {
namespace {

sim::State two_fingers() {
  sim::State s;
  s.t = 1.5;
  s.X_WO = Pose2{Vec2(0.25, -0.5), 0.125};
  s.q = {{0.1, 0.2, 0.3}, {-0.1, -0.2, -0.3}};
  s.contacts = {sim::Contact{true, 1.0, 0.0}, sim::Contact{false, 0.0, 0.0}};
  return s;
}

sim::RollPhase a_roll() {
  sim::RollPhase r;
  r.rotation = 0.5;
  r.center = Vec2(0.25, -0.5);
  r.translation = Vec2(0.1, 0.2);
  r.duration = 2.0;
  return r;
}

sim::GaitPhase a_gait() {
  sim::GaitPhase g;
  g.finger = 1;
  g.target.u = 2.0;
  g.target.choose_phi3 = true;
  return g;
}

sim::SlidePhase a_slide() {
  sim::SlidePhase sl;
  sl.motion = a_roll();
  sl.finger = 0;
  sl.u = 1.5;
  return sl;
}

TEST(SimulationMemo, ItsKeyTellsApartEveryFieldOfTheStateAndThePhases) {
  using Change = std::function<void(sim::State&, std::vector<sim::Phase>&, int&)>;
  const auto roll = [](std::vector<sim::Phase>& p) -> sim::RollPhase& {
    return std::get<sim::RollPhase>(p[0]);
  };
  const auto gait = [](std::vector<sim::Phase>& p) -> sim::GaitPhase& {
    return std::get<sim::GaitPhase>(p[1]);
  };
  const auto slide = [](std::vector<sim::Phase>& p) -> sim::SlidePhase& {
    return std::get<sim::SlidePhase>(p[2]);
  };
  const std::vector<Change> changes{
      [](sim::State&, std::vector<sim::Phase>&, int& i) { i = 4; },
      [](sim::State& s, std::vector<sim::Phase>&, int&) { s.t = 1.75; },
      [](sim::State& s, std::vector<sim::Phase>&, int&) { s.X_WO.p.x() = 0.3; },
      [](sim::State& s, std::vector<sim::Phase>&, int&) { s.X_WO.p.y() = 0.3; },
      [](sim::State& s, std::vector<sim::Phase>&, int&) { s.X_WO.theta = 0.3; },
      [](sim::State& s, std::vector<sim::Phase>&, int&) { s.q[1][2] = 0.3; },
      [](sim::State& s, std::vector<sim::Phase>&, int&) { s.contacts[1].touching = true; },
      [](sim::State& s, std::vector<sim::Phase>&, int&) { s.contacts[0].u = 1.25; },
      [](sim::State& s, std::vector<sim::Phase>&, int&) { s.contacts[0].psi = 0.25; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { roll(p).rotation = 0.25; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { roll(p).center.y() = 0.0; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { roll(p).translation.x() = 0.0; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { roll(p).duration = 3.0; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { roll(p).rolling_weight = 1.0; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) {
        roll(p).until = sim::RollPhase::Until::event;
      },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).finger = 0; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).target.u = 2.5; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).target.u.reset(); },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).target.phi3 = 0.5; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).target.elbow = -1; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).target.choose_phi3 = false; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).target.choose_elbow = true; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) {
        gait(p).target.joints = std::array<double, 3>{0.0, 0.0, 0.0};
      },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).duration = 0.75; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).settle = 0.25; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).lift = 0.5; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).samples = 10; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).via.push_back(Vec2(1, 2)); },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) {
        gait(p).via_joints.push_back({0.0, 1.0, 2.0});
      },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { gait(p).seed = 7; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { slide(p).motion.rotation = 0.0; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { slide(p).finger = 1; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { slide(p).u = 1.75; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { slide(p).normal_force = 2.0; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { slide(p).mu_kinetic = 0.5; },
      [&](sim::State&, std::vector<sim::Phase>& p, int&) { slide(p).max_holding_force = 3.0; },
      [](sim::State&, std::vector<sim::Phase>& p, int&) { p.pop_back(); },
      [](sim::State&, std::vector<sim::Phase>& p, int&) { std::swap(p[0], p[2]); },
  };
  const std::vector<sim::Phase> phases{a_roll(), a_gait(), a_slide()};
  const std::string base = SimulationMemo::key_of(two_fingers(), phases, 3);
  EXPECT_EQ(SimulationMemo::key_of(two_fingers(), phases, 3), base);
  std::set<std::string> keys{base};
  for (std::size_t k = 0; k < changes.size(); ++k) {
    sim::State s = two_fingers();
    std::vector<sim::Phase> p = phases;
    int index = 3;
    changes[k](s, p, index);
    EXPECT_TRUE(keys.insert(SimulationMemo::key_of(s, p, index)).second) << "change " << k;
  }
}

Simulated rows(std::size_t n) {
  Simulated s;
  s.trajectory.rows.resize(n);
  for (sim::TrajectoryRow& r : s.trajectory.rows) {
    r.q = {{1.0, 2.0, 3.0}};
    r.modes = {3u};
    r.slip = {0.5};
    r.torque = {1.0, 2.0, 3.0};
    r.epsilon = 0.25;
  }
  return s;
}

TEST(SimulationMemo, KeepsTheNewestSimulationsUpToItsRows) {
  SimulationMemo memo(10);
  memo.add("a", rows(4), 1);
  memo.add("b", rows(5), 2);
  ASSERT_NE(memo.find("a"), nullptr);
  EXPECT_EQ(memo.find("b")->phases_run, 2u);
  memo.add("c", rows(3), 1);  // 12 rows: the oldest goes
  EXPECT_EQ(memo.find("a"), nullptr);
  EXPECT_NE(memo.find("b"), nullptr);
  EXPECT_NE(memo.find("c"), nullptr);
  memo.add("d", rows(11), 1);  // more than the memo holds: not kept, nothing dropped
  EXPECT_EQ(memo.find("d"), nullptr);
  EXPECT_NE(memo.find("b"), nullptr);
  memo.add("c", rows(1), 1);  // held already: kept as it was
  EXPECT_EQ(memo.find("c")->result.trajectory.rows.size(), 3u);
}

TEST(SimulationMemo, ItsRowsKeepWhatTheSearchReads) {
  SimulationMemo memo(10);
  memo.add("a", rows(2), 1);
  const sim::TrajectoryRow& r = memo.find("a")->result.trajectory.rows[1];
  EXPECT_TRUE(r.modes.empty());
  EXPECT_TRUE(r.slip.empty());
  EXPECT_TRUE(r.torque.empty());
  ASSERT_EQ(r.q.size(), 1u);
  EXPECT_EQ(r.q[0][2], 3.0);
  EXPECT_EQ(r.epsilon, 0.25);
}

// The egg of scenarios/tasks turned 120°: its searches at several margin targets repeat
// thousands of rows of one another's.
TEST(SimulationMemo, ASearchPlansTheSameWithTheMemoAsWithout) {
  const Task task =
      load_task(std::string(FINGERGAIT_SOURCE_DIR) + "/scenarios/tasks/egg_points_120.yaml");
  PlannerTuning none;
  none.memo_rows = 0;
  Search with(task, PlanControl{});
  Search without(task, PlanControl{}, none);
  const PlanResult a = with.run();
  const PlanResult b = without.run();
  ASSERT_TRUE(a.found);
  ASSERT_TRUE(b.found);
  EXPECT_EQ(record::scenario_to_yaml(a.scenario), record::scenario_to_yaml(b.scenario));
  EXPECT_EQ(a.stats.simulated_rows, b.stats.simulated_rows);
  EXPECT_EQ(a.stats.expansions, b.stats.expansions);
  EXPECT_EQ(a.stats.look_ahead_steps, b.stats.look_ahead_steps);
  EXPECT_EQ(a.stats.min_epsilon, b.stats.min_epsilon);
  EXPECT_GT(a.stats.repeated_rows, 1000);
  EXPECT_EQ(b.stats.repeated_rows, 0);
}

}  // namespace
}  // namespace fingergait::plan::internal
