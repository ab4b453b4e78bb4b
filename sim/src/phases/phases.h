// Private to sim. One runner per kind of phase (scenario.h: Phase), each advancing the
// context's state through its phase and appending the phase's record, rows and events to
// the context's trajectory; a failure is thrown as RunError. PhaseRunner::run
// (simulator.cpp) is the one place that dispatches on the kind.
//
// A new kind of phase: its struct in scenario.h's Phase and its PhaseKind (scenario.h), its name
// (trajectory.cpp), its runner here and in a source of its own in this folder with its branch
// in PhaseRunner::run, and its fields and reach step in record (README.md's Layout lists them).
#pragma once

#include "fingergait/sim/scenario.h"
#include "phase_context.h"

namespace fingergait::sim::internal {

// roll.cpp: the object follows the roll's motion and the touching fingers roll on it.
void run_roll(PhaseContext& ctx, const RollPhase& roll);
// slide.cpp: as a roll, while the slide's finger slides to its u and the others hold.
void run_slide(PhaseContext& ctx, const SlidePhase& slide);
// gait.cpp: one finger lifts, moves through free space and lands or parks (sim/src/gait.h).
void run_gait(PhaseContext& ctx, const GaitPhase& gait);

}  // namespace fingergait::sim::internal
