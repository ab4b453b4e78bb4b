// Running a scenario: rolling phases under CVODE and finger gaits, with the force-closure
// test and the interference check at every step (section 7 of the paper).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "fingergait/sim/failure.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::sim {

// The initial state of a scenario: the object at its initial pose, each finger in contact
// (inverse kinematics at its u) or at its joint angles. Throws InputError when a contact
// is out of reach. A posture the engine chooses (choose_phi3) is chosen clear of the other
// bodies by `checker`, which must be one of the scenario's model; the first form makes one
// when a finger needs it (a checker costs milliseconds to build: its outline of the curve).
State initial_state(const Scenario& scenario);
State initial_state(const Scenario& scenario, const InterferenceChecker& checker);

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
  // Whether each row gets its mu_critical (trajectory.h); false leaves it +∞, for a caller
  // that does not read it (the planner's searches without planner.mu_margin): on a disk,
  // whose contacts need no friction at all, the exact test decides at rounding level and
  // mu_critical costs about 0.15 ms a row.
  bool friction_margin = true;
};

// Runs single phases from any state: the engine of run_scenario, for callers that branch
// from intermediate states (the planner). Same model, state and phase give the same
// result, bit for bit, as the phase gets inside a whole run.
class PhaseRunner {
 public:
  // Builds the interference checker once (InterferenceChecker: throws std::invalid_argument
  // for a model it cannot represent). `model` must outlive the runner.
  explicit PhaseRunner(const Model& model);

  // Runs `phase`, the run's phase number `index`, from `state`: appends its rows, events
  // and phase record to `trajectory` and leaves `state` where the phase ended. A failure
  // is returned, never thrown: the trajectory then ends at it, with the event
  // "failure: CAUSE", and the phase record ends at its time. A failure is a RunError of the
  // phase or CVODE's own (FailureKind::solver); any other exception is a bug and propagates.
  // Precondition (FINGERGAIT_DEMAND, core/error.h): `state` has one joint triple and one
  // contact per finger of the model, and every number in it is finite. `trajectory`'s summary
  // figures (max_residual, min_clearance, curve_deviation) are left to summarise().
  std::optional<RunError> run(const Phase& phase, int index, State& state, Trajectory& trajectory,
                              const RunControl& control = {}) const;

  const Model& model() const { return model_; }
  const InterferenceChecker& checker() const { return checker_; }

 private:
  const Model& model_;
  InterferenceChecker checker_;
};

// The summary figures of a trajectory: the largest residual and the smallest clearance over
// its rows, and the checker's curve deviation.
void summarise(Trajectory& trajectory, const InterferenceChecker& checker);

// Runs every phase. Never throws for a failure during the run: it is returned in
// `failure` with the trajectory up to that instant (every row complete; the failed phase
// ends at the failure's time, and an event "failure: CAUSE" records it).
RunResult run_scenario(const Scenario& scenario, const RunControl& control = {});

}  // namespace fingergait::sim
