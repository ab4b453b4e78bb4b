// Running a scenario: rolling phases under CVODE and finger gaits, with the force-closure
// test and the interference check at every step (section 7 of the paper).
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "fingergait/sim/scenario.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::sim {

// A failure during a run (numerical or geometric): the time, the phase and the cause.
class RunError : public std::runtime_error {
 public:
  RunError(double t, int phase, const std::string& cause);
  double t() const { return t_; }
  int phase() const { return phase_; }

 private:
  double t_;
  int phase_;
};

// The initial state of a scenario: the object at its initial pose, each finger in contact
// (inverse kinematics at its u) or at its joint angles. Throws InputError when a contact
// is out of reach.
State initial_state(const Scenario& scenario);

struct RunResult {
  Trajectory trajectory;
  State final_state;
  std::optional<RunError> failure;  // the run stopped early; the trajectory is kept
};

// Runs every phase. Never throws for a failure during the run: it is returned in
// `failure` with the trajectory up to that instant.
RunResult run_scenario(const Scenario& scenario);

}  // namespace fingergait::sim
