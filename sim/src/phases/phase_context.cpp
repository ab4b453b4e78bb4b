// The phase runners' shared context (phase_context.h): stopping, clearance and rows.
#include "phase_context.h"

#include <algorithm>
#include <cmath>

#include "fingergait/core/error.h"
#include "fingergait/core/friction_margin.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/load.h"
#include "fingergait/sim/rolling.h"
#include "slide.h"

namespace fingergait::sim::internal {

void PhaseContext::check_stop() const {
  if (!control_.stop) return;
  if (std::optional<std::string> cause = control_.stop()) fail(FailureKind::interrupted, *cause);
}

PhaseRecord& PhaseContext::begin_phase(PhaseKind kind, double duration, int finger) {
  FINGERGAIT_DEMAND(std::isfinite(duration) && duration >= 0.0);
  FINGERGAIT_DEMAND(finger >= -1 && finger < static_cast<int>(model.fingers.size()));
  FINGERGAIT_DEMAND((kind == PhaseKind::roll) == (finger < 0));
  PhaseRecord rec;
  rec.kind = kind;
  rec.t_start = state.t;
  rec.t_end = state.t + duration;
  rec.finger = finger;
  trajectory.phases.push_back(std::move(rec));
  return trajectory.phases.back();
}

Event PhaseContext::event(EventKind kind, int finger) const {
  Event e;
  e.t = state.t;
  e.phase = phase;
  e.kind = kind;
  e.finger = finger;
  return e;
}

const ClearanceReport& PhaseContext::clearance_now() {
  if (root_report_ && root_state_.X_WO.p == state.X_WO.p &&
      root_state_.X_WO.theta == state.X_WO.theta && root_state_.q == state.q &&
      touching_mask(root_state_) == touching_mask(state)) {
    last_ = *root_report_;
    return last_;
  }
  last_ = checker.check(state.X_WO, state.q, touching_mask(state));
  trajectory.clearance_queries += last_.queries;
  return last_;
}

void PhaseContext::remember_root_report(const State& s, const ClearanceReport& report) {
  root_state_ = s;
  root_report_ = report;
}

void PhaseContext::log_row(PhaseKind kind, const std::vector<Contact>& at_start, double clearance,
                           const Slide* slider) {
  FINGERGAIT_DEMAND((kind == PhaseKind::slide) == (slider != nullptr));
  FINGERGAIT_DEMAND(at_start.size() == state.contacts.size() &&
                    state.q.size() == model.fingers.size());
  // The rows are appended in time order (the CSV and the interpolation of frames rely on it).
  FINGERGAIT_DEMAND(trajectory.rows.empty() || trajectory.rows.back().t <= state.t);
  TrajectoryRow row;
  row.t = state.t;
  row.phase = phase;
  row.kind = kind;
  row.X_WO = state.X_WO;
  row.q = state.q;
  row.contacts = state.contacts;
  row.slip.assign(state.contacts.size(), 0.0);
  State holders_only = state;
  const int slider_finger = slider ? slider->phase.finger : -1;
  if (slider) {
    const auto f = static_cast<std::size_t>(slider_finger);
    holders_only.contacts[f].touching = false;
    row.slip[f] = slider->rates(state, state.t).v_t;
    row.holding_force = slider->holding_force(state, touching_fingers(holders_only), state.t);
  }
  const GraspReport g = grasp_report(model, holders_only);
  row.fc = g.fc;
  row.modes = g.modes;
  row.epsilon = g.epsilon;
  std::vector<double> u;
  for (const Contact& c : holders_only.contacts)
    if (c.touching) u.push_back(c.u);
  if (control_.friction_margin) row.mu_critical = mu_critical(*model.curve, u);
  // The loads and, in a slide, the slider's push carried within the hand's limits (load.h):
  // the first past a limit says why.
  const std::vector<int> holders = touching_fingers(holders_only);
  if (!model.loads.empty()) {
    LoadReport load = load_report(model, holders_only, holders);
    row.grip_force = load.grip_force;
    row.torque = std::move(load.torque);
    if (load.past_limit) row.past_limit = PastLimit{PastLimit::Limit::finger, *load.past_limit};
  }
  if (slider && !row.past_limit)
    row.past_limit = push_past_limit(model, holders_only, holders, slider->push(state, state.t),
                                     slider->phase.max_holding_force);
  row.clearance = clearance;
  for (std::size_t i = 0; i < state.contacts.size(); ++i)
    if (state.contacts[i].touching)
      row.residual =
          std::max(row.residual,
                   contact_residual(model.fingers[i], state.q[i], *model.curve, state.X_WO,
                                    state.contacts[i], at_start[i],
                                    static_cast<int>(i) == slider_finger ? slider->slip : 0.0));
  trajectory.rows.push_back(std::move(row));
}

}  // namespace fingergait::sim::internal
