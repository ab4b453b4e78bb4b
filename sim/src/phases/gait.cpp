// The gait phase (phases.h: run_gait): the gait's checked motion (sim/src/gait.h) played
// sample by sample with the quintic profile of its length, the finger in the air from the
// first sample to the last, then the settle at rest.
#include "gait.h"

#include <cmath>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "phases.h"

namespace fingergait::sim::internal {

void run_gait(PhaseContext& ctx, const GaitPhase& gait) {
  State& state = ctx.state;
  Trajectory& traj = ctx.trajectory;
  const double t0 = state.t;
  const auto fi = static_cast<std::size_t>(gait.finger);
  FINGERGAIT_DEMAND(fi < state.q.size() && state.q.size() == state.contacts.size());
  ctx.begin_phase(PhaseKind::gait, gait.duration + gait.settle, gait.finger);
  const std::vector<Contact> at_start = state.contacts;
  const GaitOutcome outcome = plan_gait(ctx.model, ctx.checker, state, gait);
  traj.clearance_queries += outcome.clearance_queries;
  if (!outcome.motion) ctx.fail(outcome.kind, outcome.cause);
  const GaitMotion& motion = *outcome.motion;
  const std::array<double, 3> q_start = state.q[fi];
  const std::vector<double> tau = gait_sample_times(q_start, motion.q);
  PhaseRecord& rec = traj.phases.back();
  FINGERGAIT_DEMAND(tau.size() == motion.q.size() && motion.clearance.size() == motion.q.size());

  // The row where the gait starts, the finger still where it was.
  ctx.log_row(PhaseKind::gait, at_start, ctx.clearance_now().clearance);
  rec.joint_speed_first = gait_joint_speed(q_start, motion.q, tau, 0, gait.duration);
  state.contacts[fi].touching = false;
  traj.events.push_back(
      ctx.event(at_start[fi].touching ? EventKind::lift : EventKind::move, gait.finger));
  const std::size_t n = motion.q.size();
  std::vector<Contact> now = at_start;
  for (std::size_t k = 0; k < n; ++k) {
    ctx.check_stop();
    state.t = t0 + gait.duration * tau[k];
    state.q[fi] = motion.q[k];
    if (k + 1 == n && motion.landing) {
      state.contacts[fi] = *motion.landing;
      now[fi] = *motion.landing;
    }
    ctx.log_row(PhaseKind::gait, now, motion.clearance[k]);
  }
  rec.joint_speed_last = gait_joint_speed(q_start, motion.q, tau, n, gait.duration);
  traj.events.push_back(
      ctx.event(motion.landing ? EventKind::place : EventKind::park, gait.finger));
  // The settle: everything at rest, a row every kSettleRowInterval.
  const double t_arrived = state.t;
  const double clearance = n > 0 ? motion.clearance.back() : ctx.clearance_now().clearance;
  const auto settle_rows =
      gait.settle > 0.0 ? static_cast<int>(std::ceil(gait.settle / kSettleRowInterval - 1e-9)) : 0;
  for (int j = 1; j <= settle_rows; ++j) {
    ctx.check_stop();
    state.t = t_arrived + gait.settle * static_cast<double>(j) / static_cast<double>(settle_rows);
    ctx.log_row(PhaseKind::gait, now, clearance);
  }
  if (settle_rows > 0) rec.joint_speed_last = 0.0;
  FINGERGAIT_DEMAND(state.t >= t0 && state.t >= rec.t_start);
  rec.t_end = state.t;
  rec.stopped_by = ctx.event(EventKind::end);
}

}  // namespace fingergait::sim::internal
