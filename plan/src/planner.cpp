// Roll-and-gait planning (planner.h): the search (search.h), then the replay of its plan.
#include "fingergait/plan/planner.h"

#include <algorithm>
#include <limits>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/simulator.h"
#include "goal_path.h"
#include "search.h"

namespace fingergait::plan {

namespace {

// The plan replayed from the start as `fingergait run` will: from its YAML.
sim::RunResult replay_of(const sim::Scenario& plan) {
  return sim::run_scenario(record::parse_scenario(record::scenario_to_yaml(plan), plan.source));
}

// The rotation still to turn after the replay: the goal's less the replay's.
double rotation_left(const Task& task, const sim::RunResult& replay) {
  return task.goal.rotation - (replay.final_state.X_WO.theta - task.scenario.initial_pose.theta);
}

// The bound on a plan's constraint residual, 1e-8, halved: an independent measure of the same
// constraints (the tip centre's distance from the contact point pushed out by the tip
// radius, which adds the misalignment to the distance) stays below the bound too. And the
// tightenings of rtol tried to keep it.
constexpr double kPlanResidual = 0.5e-8;
constexpr int kTightenings = 2;

double max_residual(const sim::RunResult& run) {
  double most = 0.0;
  for (const sim::TrajectoryRow& row : run.trajectory.rows) most = std::max(most, row.residual);
  return most;
}

// How a replay failed, for a partial plan's header: "at t = T (kind): cause", "" for none.
std::string failure_words(const sim::RunResult& replay) {
  if (!replay.failure) return "";
  return "at t = " + format_significant(replay.failure->t(), 6) + " (" +
         std::string(sim::to_string(replay.failure->kind())) + "): " + replay.failure->what();
}

// Each stage's figures from the rows of the plan's replay, the rows `run` writes: its least
// ε and clearance, the FC modes of its last row, a roll's rotation from its first row to its
// last. The search's own records are of its simulations, which a repeated period copies, the
// goal's last roll trims and a tightened rtol integrates again.
void stage_records_of(const sim::Trajectory& replay, std::vector<StageRecord>& stages) {
  for (StageRecord& st : stages) {
    const sim::TrajectoryRow* first = nullptr;
    const sim::TrajectoryRow* last = nullptr;
    double eps = internal::kInf, clear = internal::kInf;
    for (const sim::TrajectoryRow& row : replay.rows) {
      if (row.phase < st.first_phase || row.phase > st.last_phase) continue;
      if (first == nullptr) first = &row;
      last = &row;
      eps = std::min(eps, row.epsilon);
      clear = std::min(clear, row.clearance);
    }
    if (last == nullptr) continue;
    st.min_epsilon = eps;
    st.min_clearance = clear;
    st.modes = sim::modes_string(last->modes);
    if (st.kind == "roll") st.rotation = last->X_WO.theta - first->X_WO.theta;
  }
}

}  // namespace

PlanResult plan(const Task& task, const PlanControl& control) {
  // With a margin on friction the loads are carried within the limits at mu / mu_margin too,
  // so that the plan replays with exit 0 at that friction (planner.h).
  Task searched = task;
  if (task.planner.mu_margin != 1.0 && !task.scenario.model.loads.empty())
    searched.scenario.model.load_mu = task.scenario.model.mu / task.planner.mu_margin;
  internal::Search search(searched, control);
  PlanResult result = search.run();
  result.scenario.model.load_mu.reset();
  if (!result.found) {
    try {  // not after a stop: the caller asked for no more simulation
      if (!(control.stop && control.stop()))
        result.partial_fails = failure_words(replay_of(result.scenario));
    } catch (const InputError&) {
      // A partial plan the loader refuses: plan_yaml says why, in the loader's words.
    }
    return result;
  }
  sim::RunResult replay = replay_of(result.scenario);
  // A repeated period replays a rounding error away from the period simulated in the search:
  // a slide carries its slider's posture over where a gait would set it afresh, so a roll
  // that ends at an event in a copy can end a hair's breadth from where it ended in the
  // period. The last roll (until: end, its rotation the rest of the goal) then takes up what
  // the copies' rolls turned more or less, and the plan is replayed again.
  sim::RollPhase* last =
      result.scenario.phases.empty()
          ? nullptr
          : internal::on_phase(
                result.scenario.phases.back(), [](sim::RollPhase& r) { return &r; },
                [](const auto&) -> sim::RollPhase* { return nullptr; });
  const double left = rotation_left(task, replay);
  if (!replay.failure && last != nullptr && last->until == sim::RollPhase::Until::end &&
      task.goal.translation.norm() == 0.0 && std::abs(left) > task.goal.tolerance &&
      std::abs(left) <= search.tuning().trimmable) {
    last->rotation = internal::file_angle(last->rotation + left);
    if (!result.stats.stage_records.empty() && result.stats.stage_records.back().kind == "roll")
      result.stats.stage_records.back().rotation = last->rotation;
    replay = replay_of(result.scenario);
  }
  // Every row of a plan keeps its contact constraints within kPlanResidual: where the replay
  // drifts further (a long roll on a spline, at the task's rtol), the plan's integrator is
  // tightened and the plan replayed again (its rolls end at fixed extents, until: end, so it
  // is the same motion, integrated more closely).
  for (int k = 0; k < kTightenings && !replay.failure && max_residual(replay) >= kPlanResidual;
       ++k) {
    result.scenario.model.integrator.rtol *= 0.25;
    replay = replay_of(result.scenario);
  }
  const Pose2& end = replay.final_state.X_WO;
  const Pose2& start = task.scenario.initial_pose;
  const internal::GoalPath path = internal::goal_path(task);
  const double off = (end.p - start.p - task.goal.translation).norm();
  const bool at_goal = std::abs(rotation_left(task, replay)) <= path.angle_tolerance &&
                       off <= path.position_tolerance;
  // The margins of the plan are the replay's.
  if (!replay.trajectory.rows.empty()) {
    double eps = internal::kInf, clear = internal::kInf, mu = 0.0;
    for (const sim::TrajectoryRow& row : replay.trajectory.rows) {
      eps = std::min(eps, row.epsilon);
      clear = std::min(clear, row.clearance);
      mu = std::max(mu, row.mu_critical);
    }
    result.stats.min_epsilon = eps;
    result.stats.min_clearance = clear;
    result.stats.mu_critical = mu;
    stage_records_of(replay.trajectory, result.stats.stage_records);
    result.stats.rotation = end.theta - start.theta;
    result.stats.translation = end.p - start.p;
  }
  if (replay.failure || !at_goal) {
    result.found = false;
    result.partial_fails = failure_words(replay);
    if (replay.failure) {
      result.stats.blocked_by =
          "the plan found did not replay (" + std::string(replay.failure->what()) + ")";
    } else {
      // By how much, against which tolerance.
      const double missed = std::abs(rotation_left(task, replay));
      const std::string position_tolerance =
          task.goal.position_tolerance
              ? "goal.tolerance_position " + format_significant(path.position_tolerance, 3)
              : "goal.tolerance_deg " + format_significant(task.goal.tolerance / kDeg, 3) +
                    " × the object's radius " +
                    format_significant(internal::path_length_scale(task), 3) + ": " +
                    format_significant(path.position_tolerance, 3);
      result.stats.blocked_by = "the plan found missed the goal on replay: " +
                                (missed > path.angle_tolerance
                                     ? "its rotation by " + format_significant(missed / kDeg, 3) +
                                           "° (goal.tolerance_deg " +
                                           format_significant(task.goal.tolerance / kDeg, 3) + ")"
                                     : "its translation by " + format_significant(off, 3) + " (" +
                                           position_tolerance + ")");
    }
  }
  return result;
}

}  // namespace fingergait::plan
