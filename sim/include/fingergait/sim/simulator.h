// Running a scenario: rolling phases under CVODE and finger gaits, with the force-closure
// test and the interference check at every step (section 7 of the paper).
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fingergait/sim/scenario.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::sim {

// Why a run stopped early. The names (to_string) are summary.json's "failure"."kind".
enum class FailureKind {
  solver,                 // CVODE: too much work, repeated error-test or convergence failures
  singular_contact,       // κ_f + κ_o near 0: the contact equations cannot be solved for u̇
  kinematic_singularity,  // a finger's Jacobian of (c, φ_3) is singular (det J_q ≈ 0)
  unreachable,            // an inverse-kinematics target is out of the finger's reach
  interference,           // bodies that must not touch come closer than allowed
  force_closure,          // a roll or a lift without force closure of the fingers in touch
  interrupted,            // RunControl::stop was set (SIGINT or SIGTERM in the CLI)
};
std::string_view to_string(FailureKind kind);

// A failure during a run (numerical or geometric): the time, the phase, the kind and the
// cause.
class RunError : public std::runtime_error {
 public:
  RunError(double t, int phase, FailureKind kind, const std::string& cause);
  double t() const { return t_; }
  int phase() const { return phase_; }
  FailureKind kind() const { return kind_; }

 private:
  double t_;
  int phase_;
  FailureKind kind_;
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
