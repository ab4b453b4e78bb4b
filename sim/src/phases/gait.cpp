// The gait phase (phases.h: run_gait): the gait's checked motion (sim/src/gait.h) played
// sample by sample, the finger in the air from the first sample to the last.
#include "gait.h"

#include <string>
#include <vector>

#include "phases.h"

namespace fingergait::sim::internal {

void run_gait(PhaseContext& ctx, const GaitPhase& gait) {
  State& state = ctx.state;
  Trajectory& traj = ctx.trajectory;
  const double t0 = state.t;
  const auto fi = static_cast<std::size_t>(gait.finger);
  ctx.begin_phase(PhaseKind::gait, gait.duration, gait.finger);
  const std::vector<Contact> at_start = state.contacts;
  const GaitOutcome outcome = plan_gait(ctx.model, ctx.checker, state, gait);
  traj.clearance_queries += outcome.clearance_queries;
  if (!outcome.motion) ctx.fail(outcome.kind, outcome.cause);
  const GaitMotion& motion = *outcome.motion;

  state.contacts[fi].touching = false;
  traj.events.push_back(
      ctx.event(at_start[fi].touching ? EventKind::lift : EventKind::move, gait.finger));
  const std::size_t n = motion.q.size();
  for (std::size_t k = 0; k < n; ++k) {
    ctx.check_stop();
    state.t = t0 + gait.duration * static_cast<double>(k + 1) / static_cast<double>(n);
    state.q[fi] = motion.q[k];
    std::vector<Contact> start_now = at_start;
    if (k + 1 == n && motion.landing) {
      state.contacts[fi] = *motion.landing;
      start_now[fi] = *motion.landing;
    }
    ctx.log_row(PhaseKind::gait, start_now, motion.clearance[k]);
  }
  traj.events.push_back(
      ctx.event(motion.landing ? EventKind::place : EventKind::park, gait.finger));
  traj.phases.back().t_end = state.t;
  traj.phases.back().stopped_by = ctx.event(EventKind::end);
}

}  // namespace fingergait::sim::internal
