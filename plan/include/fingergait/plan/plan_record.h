// What `fingergait plan` writes of a search (and the Python package's plan): DIR/plan.yaml
// (or partial.yaml), the plan as a scenario under a comment header, and DIR/plan.json, its
// statistics.
#pragma once

#include <string>

#include "fingergait/plan/planner.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::plan {

// "12 stages (6 rolls, 6 re-grasps of 20 gaits)", "1 stage (1 roll, 0 re-grasps)", with
// " and 2 slides" after the gaits when the plan slides: a stage is a roll or a re-grasp, and a
// re-grasp is made of gaits (and slides), so that the counts add up. How plan.yaml's header
// and `fingergait plan`'s report count a plan's stages and phases.
std::string stage_counts(const PlanStats& stats);

// "reached 104.1° of 120°", and for a goal with a translation " and a translation of
// (0.31, 0.18) of (0.5, 0.3)": how far a plan (or the furthest partial plan) got.
std::string reached_words(const Task& task, const PlanStats& stats);

// ", friction margin 1.42 (needs μ ≥ 0.211)": the plan's mu / mu_critical and the friction it
// needs, as `fingergait plan`'s report gives them; "" where mu_critical is not finite.
std::string friction_words(const Task& task, const PlanStats& stats);

// plan.yaml's text (partial.yaml's when !result.found): three comment lines naming
// `task_path` and the plan's stages, rotation, ε and clearance, then
// scenario_to_yaml(result.scenario). `fingergait run` replays it as it is.
std::string plan_yaml(const std::string& task_path, const Task& task, const PlanResult& result);

// plan.json's text (two-space indents, a final newline): found, goal_rotation, rotation,
// goal_translation [x, y], translation [x, y] (reached), stages, rolls, gaits, slides, min_epsilon,
// min_clearance, mu_critical (the largest over the rows, PlanStats) and mu_margin (mu /
// mu_critical; each null where not finite), expansions, simulated_rows, repeated_rows (of
// simulated_rows, those answered from the memo: PlanStats), look_ahead_steps, wall_s, blocked_by
// (null when found) and stage_records [{kind, phases [first, last], ended_by, modes, rotation
// (rolls), min_epsilon, min_clearance}].
std::string plan_json(const Task& task, const PlanResult& result);

}  // namespace fingergait::plan
