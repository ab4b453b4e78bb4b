// The roll phase (phases.h: run_roll): the touching fingers roll on the object's motion.
#include <cstdio>
#include <string>

#include "fingergait/core/types.h"
#include "fingergait/sim/grasp.h"
#include "phases.h"
#include "rolling_motion.h"

namespace fingergait::sim::internal {
namespace {

// How far a roll got, in words: the rotation when it turns, else the translation, else the
// time.
std::string roll_progress(const RollPhase& roll, const PhaseRecord& rec, double elapsed) {
  char text[96];
  if (roll.rotation != 0.0) {
    std::snprintf(text, sizeof text, "%.2f° of %.2f°", rec.rotation * 180.0 / kPi,
                  roll.rotation * 180.0 / kPi);
  } else if (roll.translation.norm() > 0.0) {
    std::snprintf(text, sizeof text, "a translation of %.4g of %.4g", rec.translation.norm(),
                  roll.translation.norm());
  } else {
    std::snprintf(text, sizeof text, "t = %.4g s of %.4g s", elapsed, roll.duration);
  }
  return text;
}

}  // namespace

void run_roll(PhaseContext& ctx, const RollPhase& roll) {
  const double t0 = ctx.state.t;
  ctx.begin_phase(PhaseKind::roll, roll.duration);
  const std::vector<int> holders = touching_fingers(ctx.state);
  const GraspReport g0 = grasp_report(ctx.model, ctx.state);
  if (!g0.fc)
    ctx.fail(FailureKind::force_closure, "roll starts without force closure of the contacts " +
                                             contact_list(ctx.state, holders));
  const ObjectMotion object{ctx.state.X_WO, t0,          roll.duration,
                            roll.rotation,  roll.center, roll.translation};
  const MotionSpec spec{.roll = roll, .object = object, .holders = holders, .slider = nullptr};
  const Event ended = integrate_motion(ctx, spec);
  PhaseRecord& rec = ctx.trajectory.phases.back();
  rec.stopped_by = ended;
  if (ended.kind == EventKind::end || roll.until == RollPhase::Until::event) return;
  // The commanded motion had to be completed: say how far it got and what stopped it.
  fail_unfinished(ctx, spec, ended, "roll stopped at " + roll_progress(roll, rec, ctx.state.t - t0),
                  g0.epsilon);
}

}  // namespace fingergait::sim::internal
