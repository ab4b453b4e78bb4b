// Private to sim. What every phase runner works on (phases.h): the model, the interference
// checker, the caller's control, the state it advances and the trajectory it appends to, and
// the rows it logs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fingergait/sim/failure.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/simulator.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::sim::internal {

struct Slide;

class PhaseContext {
 public:
  PhaseContext(const Model& m, const InterferenceChecker& c, const RunControl& control, State& s,
               Trajectory& t, int index)
      : model(m), checker(c), state(s), trajectory(t), phase(index), control_(control) {}

  const Model& model;
  const InterferenceChecker& checker;
  State& state;
  Trajectory& trajectory;
  const int phase;  // the run's phase number

  // Ends the phase here (FailureKind::interrupted) when the caller asked the run to stop.
  void check_stop() const;

  // Appends the record of this phase, of `kind` (a gait's or a slide's `finger`), planned to
  // last `duration` from the current state's time, and returns it.
  PhaseRecord& begin_phase(PhaseKind kind, double duration, int finger = -1);

  // An event of this phase at the current state's time (of `finger`, for a gait's).
  Event event(EventKind kind, int finger = -1) const;

  // A failure of this phase at the current state's time.
  [[noreturn]] void fail(FailureKind kind, const std::string& cause) const {
    throw RunError(state.t, phase, kind, cause);
  }

  // The clearance report of the current state: the root function's (remember_root_report)
  // when it was computed for this very state, as CVODE evaluates the roots at the step it
  // returns; else a query of the checker. Kept as last_clearance().
  const ClearanceReport& clearance_now();
  const ClearanceReport& last_clearance() const { return last_; }
  // A report the root function computed for state `s`.
  void remember_root_report(const State& s, const ClearanceReport& report);
  void forget_root_report() { root_report_.reset(); }

  // Appends the row of the current state, of a phase of `kind`, whose contacts started the
  // phase as `at_start` (for the residual's arc balance), with its clearance. In a slide
  // (`slider` given) the grasp figures are the holders', and the row has the slider's slip
  // and the holders' holding force.
  void log_row(PhaseKind kind, const std::vector<Contact>& at_start, double clearance,
               const Slide* slider = nullptr);

 private:
  const RunControl& control_;
  ClearanceReport last_;
  std::optional<ClearanceReport> root_report_;
  State root_state_;
};

}  // namespace fingergait::sim::internal
