// Roll-and-gait planning (planner.h): the search (search.h), then the replay of its plan.
#include "fingergait/plan/planner.h"

#include <algorithm>
#include <limits>
#include <string>

#include "fingergait/sim/simulator.h"
#include "search.h"

namespace fingergait::plan {

PlanResult plan(const sim::Task& task, const PlanControl& control) {
  PlanResult result = internal::Search(task, control).run();
  if (!result.found) return result;
  // The plan is replayed from the start as `fingergait run` will: from its YAML.
  const sim::RunResult replay = sim::run_scenario(
      sim::parse_scenario(sim::scenario_to_yaml(result.scenario), result.scenario.source));
  const Pose2& end = replay.final_state.X_WO;
  const Pose2& start = task.scenario.initial_pose;
  // The displacement within the distance the rotation's tolerance moves the farthest point.
  const double reach = std::max(1.0, task.scenario.model.curve->max_radius());
  const bool at_goal =
      std::abs(end.theta - start.theta - task.goal.rotation) <= task.goal.tolerance &&
      (end.p - start.p - task.goal.translation).norm() <= task.goal.tolerance * reach;
  // The margins of the plan are the replay's (a repeated period replays a rounding error
  // away from the period simulated in the search).
  if (!replay.trajectory.rows.empty()) {
    double eps = internal::kInf, clear = internal::kInf;
    for (const sim::TrajectoryRow& row : replay.trajectory.rows) {
      eps = std::min(eps, row.epsilon);
      clear = std::min(clear, row.clearance);
    }
    result.stats.min_epsilon = eps;
    result.stats.min_clearance = clear;
  }
  if (replay.failure || !at_goal) {
    result.found = false;
    result.stats.blocked_by =
        "the plan found did not replay (" +
        (replay.failure ? std::string(replay.failure->what()) : std::string("goal missed")) + ")";
  }
  return result;
}

}  // namespace fingergait::plan
