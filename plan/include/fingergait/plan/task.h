// A planning task (`fingergait plan`, planner.h): a scenario without phases, whose
// initial.fingers may be left out (the planner then chooses the initial grasp), with a goal
// and the planner's settings; and its file, YAML read and validated (a task is not written).
//
// The file format (record/scenario_yaml.h has the scenario's keys) adds two keys to a
// scenario's and drops phases:
//
//   goal:                            # required: rotation_deg, translation or both, or pose
//     rotation_deg: 120              # signed (negative: clockwise), any magnitude; default 0;
//                                    # a round angle in radians (0 < |v| ≤ 2π and within
//                                    # 1e-4 of a multiple of π/12: 3.14159, 2.0943951) is
//                                    # refused as one
//     translation: [0, 0]            # the object's displacement, default none; the planner
//                                    # moves the object along the straight line in (x, y, θ)
//                                    # to the goal, a pure translation too
//     pose: [x, y, theta_deg]        # instead of the two above: the goal pose, absolute
//                                    # (the rotation and translation from initial.pose)
//     tolerance_deg: 5.7295779513e-5 # optional, > 0: how close the final θ must come
//                                    # (default 1e-6 rad: a replay within it of its own plan
//                                    # is the same motion; long plans drift by a few 1e-8)
//     tolerance_position: 1e-6       # optional, > 0: how close the final position must come
//                                    # (default tolerance_deg's angle times max(1, the
//                                    # object's largest radius), the distance that angle
//                                    # moves its farthest point)
//                                    # A goal of no motion is refused.
//   planner:                         # optional, every key optional
//     max_stages: 40                 # 1 … 1000: rolls plus re-grasping stages
//     min_epsilon: 0                 # ≥ 0: a floor on ε at every instant
//     seed: 1                        # 0 … 4294967295
//     budget: 600000                 # 1 … 1e9 simulated rows (CVODE steps and gait samples);
//                                    # default 600000 per started 360° of the goal
//     allow_slide: false             # true: a touching finger may also be relocated by a
//                                    # slide (section 7.4) where a gait would lift it
//     settle: 0.2                    # ≥ 0, seconds: every gait that puts a finger down
//                                    # rests this long before the next lift or roll
//     mu_margin: 1                   # 1 … 1000: every row stays force-closure at
//                                    # mu / mu_margin (1: at mu, today's plans)
//
// Validated like a scenario, with the same one-line errors, through record's field tables
// (record/yaml_fields.h; plan/src/task_yaml.cpp holds the goal's and the planner's): "t.yaml
// line 16: goal.tolerance_deg: must be > 0, got 0", or for text made from a mapping
// (record::TextOrigin::mapping: a Python dict) the key path alone, "<task>: goal.rotation_deg:
// rotation_deg is in degrees; 3.14159 looks like radians (180°?): write the angle in degrees".
// Refused besides: phases ("phases: a task has no phases: the planner finds them"), and a finger
// whose base is beyond its reach of the object at its initial pose.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "fingergait/core/types.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::plan {

struct Goal {
  double rotation = 0.0;  // rad
  Vec2 translation = Vec2::Zero();
  // rad; 1e-6 rad: a replay within it of its own plan is the same motion (a long plan's
  // replay drifts by a few 1e-8 rad; 1e-6° was missed by 720° plans).
  double tolerance = 1e-6;
  // The translation's tolerance (the object's units); unset: tolerance times max(1, the
  // object's largest radius), the distance that angle moves its farthest point.
  std::optional<double> position_tolerance;
};
struct PlannerSettings {
  int max_stages = 40;
  double min_epsilon = 0.0;
  std::uint32_t seed = 1;
  // Simulated rows (CVODE steps and gait samples) the search may spend; 0: the default,
  // 600000 and as much again per further 360° of the goal's rotation (plan/src/search.h).
  long budget = 0;
  bool allow_slide = false;
  // Seconds every gait that puts a finger down settles for (sim::GaitPhase::settle), ≥ 0.
  double settle = 0.2;
  // ≥ 1: every row of the plan stays force-closure at mu / mu_margin (its mu_critical, sim/
  // trajectory.h, below that), so the plan replays with exit 0 at that friction too.
  double mu_margin = 1.0;
};
struct Task {
  sim::Scenario scenario;      // phases empty; initial empty when not given
  bool initial_given = false;  // initial.fingers was in the file
  Goal goal;
  PlannerSettings planner;
};

// Reads and validates the task file at `path` (source = path in messages).
Task load_task(const std::string& path);
// The same for YAML text; `source` names it in messages (and a relative points:FILE is found
// beside it), `origin` says how they place a field.
Task parse_task(const std::string& yaml_text, const std::string& source,
                record::TextOrigin origin = record::TextOrigin::file);

}  // namespace fingergait::plan
