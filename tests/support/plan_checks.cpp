#include "support/plan_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/types.h"
#include "fingergait/core/wrench.h"
#include "fingergait/record/scenario_yaml.h"
#include "support/lp_force_closure.h"
#include "support/self_overlap.h"

namespace fingergait::test_support {

void expect_physical(const plan::Task& task, const plan::PlanResult& r, const sim::RunResult& run) {
  for (const sim::Phase& ph : r.scenario.phases)
    if (const auto* roll = std::get_if<sim::RollPhase>(&ph)) {
      EXPECT_EQ(roll->until, sim::RollPhase::Until::end);
    }
  const sim::Trajectory& tr = run.trajectory;
  ASSERT_EQ(tr.phases.size(), r.scenario.phases.size());
  for (std::size_t k = 0; k < tr.phases.size(); ++k) {
    SCOPED_TRACE("phase " + std::to_string(k));
    EXPECT_LT(tr.phases[k].joint_speed_first, 1e-12);
    EXPECT_LT(tr.phases[k].joint_speed_last, 1e-12);
    const auto* gait = std::get_if<sim::GaitPhase>(&r.scenario.phases[k]);
    if (gait == nullptr || !gait->target.u) continue;
    EXPECT_EQ(gait->settle, task.planner.settle);
    // The rows of the settle: the finger arrived and nothing moves.
    const double arrived = tr.phases[k].t_start + gait->duration;
    EXPECT_NEAR(tr.phases[k].t_end - arrived, task.planner.settle, 1e-12);
    const sim::TrajectoryRow* at = nullptr;
    int resting = 0;
    for (const sim::TrajectoryRow& row : tr.rows) {
      if (row.phase != static_cast<int>(k) || row.t < arrived - 1e-12) continue;
      if (at == nullptr) at = &row;
      EXPECT_EQ(row.q, at->q);
      EXPECT_EQ(row.X_WO.theta, at->X_WO.theta);
      ++resting;
    }
    if (task.planner.settle > 0.0) {
      EXPECT_GE(resting, 2);
    }
  }
  // The friction it needs: the largest mu_critical of its rows, below mu / mu_margin.
  double needs = 0.0;
  for (const sim::TrajectoryRow& row : tr.rows) needs = std::max(needs, row.mu_critical);
  EXPECT_EQ(r.stats.mu_critical, needs);
  EXPECT_LT(needs * task.planner.mu_margin, task.scenario.model.mu);
  const sim::Model& m = task.scenario.model;
  std::vector<RawFinger> raw;
  for (const sim::FingerModel& f : m.fingers)
    raw.push_back(
        {{f.X_WB.p.x(), f.X_WB.p.y(), f.X_WB.theta}, f.links, f.link_width, f.tip_radius});
  int overlapping = 0;
  for (const sim::TrajectoryRow& row : tr.rows)
    for (std::size_t i = 0; i < raw.size(); ++i)
      if (!self_overlaps(raw[i], row.q[i]).empty() && overlapping++ < 3)
        ADD_FAILURE() << "finger " << i + 1 << " overlaps itself at t = " << row.t << ": "
                      << self_overlaps(raw[i], row.q[i])[0];
  EXPECT_EQ(overlapping, 0);
}

void expect_sound(const plan::Task& task, const plan::PlanResult& r,
                  const PlanCheckLimits& limits) {
  ASSERT_TRUE(r.found) << r.stats.blocked_by;
  const sim::Scenario replayed =
      record::parse_scenario(record::scenario_to_yaml(r.scenario), r.scenario.source);
  const sim::RunResult run = sim::run_scenario(replayed);
  ASSERT_FALSE(run.failure) << run.failure->what();
  expect_physical(task, r, run);
  // The pose reached, within the goal's tolerances.
  const sim::Model& m = task.scenario.model;
  const Pose2& start = task.scenario.initial_pose;
  const Pose2& end = run.final_state.X_WO;
  EXPECT_NEAR(end.theta - start.theta, task.goal.rotation, task.goal.tolerance);
  const Vec2 moved = end.p - start.p;
  EXPECT_LE((moved - task.goal.translation).norm(),
            task.goal.position_tolerance.value_or(task.goal.tolerance *
                                                  std::max(1.0, m.curve->max_radius())))
      << "moved by (" << moved.x() << ", " << moved.y() << ") for (" << task.goal.translation.x()
      << ", " << task.goal.translation.y() << ")";
  double min_eps = 1e300, max_residual = 0.0;
  for (const sim::TrajectoryRow& row : run.trajectory.rows) {
    // In a slide row the holders, without the slider, must hold; their holding force is finite.
    const int slider = row.kind == sim::PhaseKind::slide
                           ? run.trajectory.phases[static_cast<std::size_t>(row.phase)].finger
                           : -1;
    if (slider >= 0) {
      ASSERT_TRUE(row.holding_force) << "t = " << row.t;
      ASSERT_TRUE(std::isfinite(*row.holding_force)) << "t = " << row.t;
    }
    std::vector<double> u;
    for (std::size_t i = 0; i < row.contacts.size(); ++i)
      if (row.contacts[i].touching && static_cast<int>(i) != slider) u.push_back(row.contacts[i].u);
    ASSERT_GE(u.size(), 2u) << "t = " << row.t;
    const std::vector<Wrench> w = grasp_map(*m.curve, u, m.mu);
    ASSERT_TRUE(lp_force_closure(w)) << "t = " << row.t;
    ASSERT_TRUE(row.fc) << "t = " << row.t;
    ASSERT_GT(row.clearance, 0.0) << "t = " << row.t;
    max_residual = std::max(max_residual, row.residual);
    min_eps = std::min(min_eps, row.epsilon);
  }
  EXPECT_LT(max_residual, limits.max_residual);
  EXPECT_EQ(min_eps, r.stats.min_epsilon);
  EXPECT_GE(r.stats.min_epsilon, task.planner.min_epsilon);
  // Stage records cover the plan's phases in order, each with its rows' least ε and
  // clearance in the replay (bit for bit: the replay is the plan's own), and its last row's
  // FC modes.
  int next = 0;
  for (const plan::StageRecord& s : r.stats.stage_records) {
    EXPECT_EQ(s.first_phase, next);
    next = s.last_phase + 1;
    double eps = 1e300, clear = 1e300;
    const sim::TrajectoryRow* last = nullptr;
    for (const sim::TrajectoryRow& row : run.trajectory.rows)
      if (row.phase >= s.first_phase && row.phase <= s.last_phase) {
        eps = std::min(eps, row.epsilon);
        clear = std::min(clear, row.clearance);
        last = &row;
      }
    ASSERT_NE(last, nullptr) << "stage of phases " << s.first_phase << "-" << s.last_phase;
    EXPECT_EQ(s.min_epsilon, eps) << "stage of phases " << s.first_phase << "-" << s.last_phase;
    EXPECT_EQ(s.min_clearance, clear) << "stage of phases " << s.first_phase << "-" << s.last_phase;
    EXPECT_EQ(s.modes, sim::modes_string(last->modes)) << "stage of phases " << s.first_phase;
  }
  EXPECT_EQ(next, static_cast<int>(r.scenario.phases.size()));
  EXPECT_EQ(r.stats.stages, static_cast<int>(r.stats.stage_records.size()));
}

}  // namespace fingergait::test_support
