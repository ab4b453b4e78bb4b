// The slide phase (phases.h: run_slide) and its slider (slide.h).
#include "slide.h"

#include <string>

#include "fingergait/core/error.h"
#include "fingergait/core/holding_force.h"
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"
#include "fingergait/sim/grasp.h"
#include "phases.h"
#include "rolling_motion.h"

namespace fingergait::sim::internal {

SlidingRates Slide::rates(const State& s, double t) const {
  const auto i = static_cast<std::size_t>(phase.finger);
  FINGERGAIT_ASSERT(i < model.fingers.size() && i < s.q.size() && i < s.contacts.size());
  return sliding_rates(model.fingers[i], s.q[i], *model.curve, s.contacts[i].u, path.udot(t),
                       s.X_WO, motion.twist(t), phase.motion.rolling_weight);
}

int Slide::slip_sign(const State& s, double t) const {
  const auto i = static_cast<std::size_t>(phase.finger);
  const double v_dir =
      sliding_rates(model.fingers[i], s.q[i], *model.curve, s.contacts[i].u, path.u1 - path.u0,
                    s.X_WO, motion.twist_per_rate(t), phase.motion.rolling_weight)
          .v_t;
  return (v_dir > 0.0) - (v_dir < 0.0);
}

Wrench Slide::push(const State& s, double t) const {
  return sliding_wrench(*model.curve, s.contacts[static_cast<std::size_t>(phase.finger)].u,
                        phase.normal_force, phase.mu_kinetic, slip_sign(s, t));
}

double Slide::holding_force(const State& s, const std::vector<int>& holders, double t) const {
  std::vector<double> u;
  for (const int i : holders) {
    FINGERGAIT_DEMAND(i != phase.finger && s.contacts[static_cast<std::size_t>(i)].touching);
    u.push_back(s.contacts[static_cast<std::size_t>(i)].u);
  }
  const std::vector<Wrench> w = grasp_map(*model.curve, u, model.mu);
  return fingergait::holding_force(w, push(s, t));
}

void run_slide(PhaseContext& ctx, const SlidePhase& slide) {
  const State& state = ctx.state;
  const double t0 = state.t;
  const auto f = static_cast<std::size_t>(slide.finger);
  FINGERGAIT_DEMAND(f < state.contacts.size());
  ctx.begin_phase(PhaseKind::slide, slide.motion.duration, slide.finger);
  if (!state.contacts[f].touching)
    ctx.fail(FailureKind::unreachable,
             "finger " + std::to_string(f + 1) + " cannot slide: it is not in contact");
  std::vector<int> holders = touching_fingers(state);
  std::erase(holders, slide.finger);
  State holders_state = state;
  holders_state.contacts[f].touching = false;
  const GraspReport g0 = grasp_report(ctx.model, holders_state);
  if (!g0.fc)
    ctx.fail(FailureKind::force_closure,
             "slide starts without force closure of the holders " + contact_list(state, holders));
  const RollPhase& m = slide.motion;
  const double u0 = state.contacts[f].u;
  Slide slider{
      .model = ctx.model,
      .phase = slide,
      .path = ContactPath{u0, slide_end(u0, slide.u), t0, m.duration},
      .motion = ObjectMotion{state.X_WO, t0, m.duration, m.rotation, m.center, m.translation},
      .slip = 0.0};
  const MotionSpec spec{.roll = m, .object = slider.motion, .holders = holders, .slider = &slider};
  const Event ended = integrate_motion(ctx, spec);
  ctx.trajectory.phases.back().stopped_by = ended;
  if (ended.kind == EventKind::end || m.until == RollPhase::Until::event) return;
  fail_unfinished(ctx, spec, ended,
                  "slide of finger " + std::to_string(f + 1) +
                      " stopped at u = " + format_significant(state.contacts[f].u, 4) + " of " +
                      format_significant(slide.u, 4),
                  g0.epsilon);
}

}  // namespace fingergait::sim::internal
