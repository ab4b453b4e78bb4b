// The checks every planned task gets in the tests (tests/plan/planner_test.cpp,
// tests/plan/hidden_tasks_test.cpp), by means the planner does not use: the plan replayed from
// its written YAML by the simulator, and every row of the replay judged by the independent
// references of this folder — the GLPK LP force-closure test (lp_force_closure.h) of the
// touching fingers' contacts, and the geometric self-overlap test of every finger
// (self_overlap.h) — with the residual, the clearance, the phases at rest, the rolls
// `until: end` and the pose reached.
//
// The pose reached is judged against the goal's documented tolerances
// (record/scenario_yaml.h: goal): the rotation within goal.tolerance, the translation within
// goal.position_tolerance, by default goal.tolerance · max(1, the object's largest radius).
//
// GoogleTest assertions: a check that fails adds a failure to the calling test.
#pragma once

#include "fingergait/plan/planner.h"
#include "fingergait/plan/task.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"

namespace fingergait::test_support {

struct PlanCheckLimits {
  // The largest kinematic residual of any row (the contact constraints' drift).
  double max_residual = 1e-8;
};

// The plan is one a hand can carry out: no roll until: event, every phase at rest in its
// first and last rows, every gait that puts a finger down followed by planner.settle at
// rest, the friction it needs below mu / mu_margin, and no finger overlapping itself in any
// row (an independent geometric test).
void expect_physical(const plan::Task& task, const plan::PlanResult& r, const sim::RunResult& run);

// Replays the plan from its YAML and checks it: expect_physical, the pose reached, and in
// every row the touching fingers (a slide's holders) force-closure by the LP and by the row,
// a slide's holding force finite, the clearance positive, the residual below
// limits.max_residual; the smallest ε the one reported and at least planner.min_epsilon,
// and the stage records covering the phases in order.
void expect_sound(const plan::Task& task, const plan::PlanResult& r,
                  const PlanCheckLimits& limits = {});

}  // namespace fingergait::test_support
