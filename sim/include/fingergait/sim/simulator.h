// Running a scenario: rolling phases under CVODE and finger gaits, with the force-closure
// test and the interference check at every step (section 7 of the paper).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "fingergait/sim/failure.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::sim {

// The initial state of a scenario: the object at its initial pose, each finger in contact
// (inverse kinematics at its u) or at its joint angles. Throws InputError when a contact
// is out of reach.
State initial_state(const Scenario& scenario);

struct RunResult {
  Trajectory trajectory;
  State final_state;
  std::optional<RunError> failure;  // the run stopped early; the trajectory is kept
};

// What a caller can do to a run from outside: `stop` is asked before every step; when it
// returns a cause (e.g. "interrupted by SIGINT", after a signal handler set a flag), the
// run ends there with FailureKind::interrupted and that cause.
struct RunControl {
  std::function<std::optional<std::string>()> stop;
};

// Runs every phase. Never throws for a failure during the run: it is returned in
// `failure` with the trajectory up to that instant (every row complete; the failed phase
// ends at the failure's time, and an event "failure: CAUSE" records it).
RunResult run_scenario(const Scenario& scenario, const RunControl& control = {});

}  // namespace fingergait::sim
