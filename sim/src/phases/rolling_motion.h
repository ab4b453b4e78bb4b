// Private to sim. The motion that rolls and slides share (roll.cpp, slide.cpp): the object
// follows a prescribed motion (rolling.h: ObjectMotion) and every touching finger rolls on
// it without slipping, except a slide's slider, which slides along its path (slide.h).
// CVODE integrates
//   y = [x, y, θ, q (finger-major), (u, ψ) of each finger in touch, δ of the slider]
// to the motion's end or to its first event.
//
// The events are found by witness functions, each one of CVODE's root functions:
//   fc_surface     e_s(u) of each FC-surface of the holders (core/fc_surface.h, eq. 4.1–4.6;
//                  the holders are the touching fingers but the slider): its sign changes
//                  where the holders may lose force closure, an fc_lost event when they have;
//   clearance      the clearance less clearance_threshold: falling through 0 is a clearance
//                  event of the closest pair;
//   joint_limit    q − lower and upper − q of each limited joint: 0 is a joint_limit event;
//   holding_force  max_holding_force − the holders' holding force (a slide with that bound):
//                  falling through 0 is a holding_force event.
// A row whose holders are not force-closure between two sign checks ends the motion too (an
// fc_lost event), as does a row past a limit (TrajectoryRow::past_limit, decided for the
// loads and the slider's push alike by sim/load.h: past_limit): a load_limit event, or a
// holding_force event where the slide's max_holding_force is the limit — the holding_force
// witness only locates where the holding force crosses that bound between two rows.
#pragma once

#include <string>
#include <vector>

#include "fingergait/sim/event.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/rolling.h"
#include "fingergait/sim/scenario.h"
#include "phase_context.h"
#include "slide.h"

namespace fingergait::sim::internal {

struct MotionSpec {
  const RollPhase& roll;       // duration, rolling_weight and center (a slide's motion)
  const ObjectMotion& object;  // the object's motion from the phase's start
  std::vector<int> holders;    // the touching fingers that roll (all but the slider)
  Slide* slider = nullptr;     // a slide's slider; nullptr in a roll
};

// Integrates the motion from ctx.state, logging a row at the start and at every accepted
// step, and returns the event that ended it (EventKind::end: the motion completed), which it
// also appends to the trajectory's events. The phase's record (trajectory.phases.back(),
// pushed by the caller) follows the rows: t_end, and the rotation and translation achieved.
// Throws RunError for a start at or below the clearance threshold, too many steps, a
// singularity of the contact equations and CVODE's own failures.
Event integrate_motion(PhaseContext& ctx, const MotionSpec& spec);

// Throws the failure of a motion that had to complete (until: end) but ended at `event`:
// "<what> <progress>: <why>", `why` from the event and the last row. `epsilon_at_start` is
// the holders' ε where the phase began (for a loss of force closure at the first step).
[[noreturn]] void fail_unfinished(const PhaseContext& ctx, const MotionSpec& spec,
                                  const Event& event, const std::string& what_and_progress,
                                  double epsilon_at_start);

}  // namespace fingergait::sim::internal
