// The rolling motion of rolls and slides under CVODE, its witness functions and its events
// (rolling_motion.h).
#include "rolling_motion.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string_view>

#include "fingergait/contact/contact_equations.h"
#include "fingergait/core/error.h"
#include "fingergait/core/fc_surface.h"
#include "fingergait/core/io.h"
#include "sundials.h"

namespace fingergait::sim::internal {
namespace {

// One root function of the motion and the event its zero stands for.
struct Witness {
  enum class Kind { fc_surface, clearance, joint_limit, holding_force };
  Kind kind = Kind::fc_surface;
  std::size_t surface = 0;  // fc_surface: which of the holders' FC-surfaces
  int finger = -1;          // joint_limit: 0-based
  int joint = -1;           // joint_limit: 0-based
  bool upper = false;       // joint_limit: the upper bound
  double limit = 0.0;       // joint_limit: the bound's value
};

// The witnesses of a motion, in the order their events take precedence at one step: the
// FC-surfaces, the clearance, the joint limits, the holding force.
std::vector<Witness> witnesses_of(const Model& model, std::size_t surfaces, bool holding_bound) {
  std::vector<Witness> w;
  const auto of_kind = [](Witness::Kind kind) {
    Witness x;
    x.kind = kind;
    return x;
  };
  for (std::size_t s = 0; s < surfaces; ++s) {
    w.push_back(of_kind(Witness::Kind::fc_surface));
    w.back().surface = s;
  }
  w.push_back(of_kind(Witness::Kind::clearance));
  for (std::size_t i = 0; i < model.fingers.size(); ++i)
    for (int j = 0; j < 3; ++j)
      if (const auto& l = model.fingers[i].limits[static_cast<std::size_t>(j)]) {
        const int f = static_cast<int>(i);
        for (const bool upper : {false, true}) {
          Witness x = of_kind(Witness::Kind::joint_limit);
          x.finger = f;
          x.joint = j;
          x.upper = upper;
          x.limit = upper ? l->upper : l->lower;
          w.push_back(x);
        }
      }
  if (holding_bound) w.push_back(of_kind(Witness::Kind::holding_force));
  return w;
}

// The event of witness `w`, whose root CVODE found with direction `direction` (> 0 rising,
// < 0 falling) at a step whose row is `row`; none when that crossing is not an event (an
// FC-surface crossed while the holders stay force-closure, a clearance or a holding-force
// margin that rises).
std::optional<Event> event_of(const Witness& w, int direction, const TrajectoryRow& row,
                              const ClearanceReport& clearance) {
  Event e;
  e.t = row.t;
  e.phase = row.phase;
  switch (w.kind) {
    case Witness::Kind::fc_surface:
      if (row.fc) return std::nullopt;
      e.kind = EventKind::fc_lost;
      return e;
    case Witness::Kind::clearance:
      if (direction >= 0) return std::nullopt;
      e.kind = EventKind::clearance;
      e.pair = clearance.closest;
      return e;
    case Witness::Kind::joint_limit:
      e.kind = EventKind::joint_limit;
      e.finger = w.finger;
      e.joint = w.joint;
      return e;
    case Witness::Kind::holding_force:
      if (direction >= 0) return std::nullopt;
      e.kind = EventKind::holding_force;
      return e;
  }
  return std::nullopt;
}

// The state vector's layout: [x, y, θ, q (finger-major), (u, ψ) per finger in touch, δ].
struct Layout {
  std::size_t fingers = 0;
  std::vector<int> touching;
  std::size_t contact_offset = 0;  // of the first (u, ψ)
  std::size_t slip_index = 0;      // of δ, when there is a slider

  std::size_t q(std::size_t finger, int joint) const {
    return 3 + 3 * finger + static_cast<std::size_t>(joint);
  }
  std::size_t u(std::size_t k) const { return contact_offset + 2 * k; }
  std::size_t psi(std::size_t k) const { return contact_offset + 2 * k + 1; }

  std::vector<double> pack(const State& s, bool with_slip) const {
    std::vector<double> y{s.X_WO.p.x(), s.X_WO.p.y(), s.X_WO.theta};
    for (const auto& q : s.q) y.insert(y.end(), q.begin(), q.end());
    for (const int i : touching) {
      y.push_back(s.contacts[static_cast<std::size_t>(i)].u);
      y.push_back(s.contacts[static_cast<std::size_t>(i)].psi);
    }
    FINGERGAIT_DEMAND(y.size() == slip_index);
    if (with_slip) y.push_back(0.0);
    return y;
  }
  void unpack(std::span<const double> y, State& s) const {
    s.X_WO = Pose2{Vec2(y[0], y[1]), y[2]};
    for (std::size_t i = 0; i < fingers; ++i) s.q[i] = {y[q(i, 0)], y[q(i, 1)], y[q(i, 2)]};
    for (std::size_t k = 0; k < touching.size(); ++k) {
      Contact& c = s.contacts[static_cast<std::size_t>(touching[k])];
      c.u = y[u(k)];
      c.psi = y[psi(k)];
    }
  }
};

}  // namespace

Event integrate_motion(PhaseContext& ctx, const MotionSpec& spec) {
  const Model& model = ctx.model;
  const Curve& curve = *model.curve;
  State& state = ctx.state;
  Trajectory& traj = ctx.trajectory;
  Slide* const slider = spec.slider;
  const PhaseKind kind = slider ? PhaseKind::slide : PhaseKind::roll;
  const std::string what(to_string(kind));
  const double t0 = state.t, t_end = t0 + spec.roll.duration;
  const int slider_finger = slider ? slider->phase.finger : -1;
  // The phase's state on entry: its record pushed, a slider in contact, the holders touching.
  FINGERGAIT_DEMAND(!traj.phases.empty() && traj.phases.back().kind == kind);
  FINGERGAIT_DEMAND(!slider || state.contacts[static_cast<std::size_t>(slider_finger)].touching);
  for (const int h : spec.holders)
    FINGERGAIT_DEMAND(h != slider_finger && state.contacts[static_cast<std::size_t>(h)].touching);

  Layout layout;
  layout.fingers = model.fingers.size();
  layout.touching = touching_fingers(state);
  layout.contact_offset = 3 + 3 * layout.fingers;
  layout.slip_index = layout.contact_offset + 2 * layout.touching.size();
  const std::vector<double> y0 = layout.pack(state, slider != nullptr);
  const std::vector<Contact> at_start = state.contacts;

  OdeRhs rhs = [&](double t, std::span<const double> y, std::span<double> ydot) {
    const Twist2 V = spec.object.twist(t);
    const Pose2 X{Vec2(y[0], y[1]), y[2]};
    ydot[0] = V.v.x();
    ydot[1] = V.v.y();
    ydot[2] = V.omega;
    std::fill(ydot.begin() + 3, ydot.end(), 0.0);
    for (std::size_t k = 0; k < layout.touching.size(); ++k) {
      const auto i = static_cast<std::size_t>(layout.touching[k]);
      const std::array<double, 3> q{y[layout.q(i, 0)], y[layout.q(i, 1)], y[layout.q(i, 2)]};
      const double u = y[layout.u(k)];
      RollingRates r;
      try {
        if (layout.touching[k] == slider_finger) {
          const SlidingRates sr = sliding_rates(model.fingers[i], q, curve, u, slider->path.udot(t),
                                                X, V, spec.roll.rolling_weight);
          r = RollingRates{sr.qdot, sr.udot, sr.psidot};
          ydot[layout.slip_index] = sr.v_t;
        } else {
          r = rolling_rates(model.fingers[i], q, curve, u, X, V, spec.roll.rolling_weight);
        }
      } catch (const RollingSingularity& e) {
        throw RunError(t, ctx.phase,
                       e.kind() == RollingSingularity::Kind::contact
                           ? FailureKind::singular_contact
                           : FailureKind::kinematic_singularity,
                       "finger " + std::to_string(i + 1) + ": " + e.what());
      } catch (const contact::ContactEquationError& e) {
        throw RunError(t, ctx.phase, FailureKind::solver,
                       "finger " + std::to_string(i + 1) + ": " + e.what());
      }
      for (int j = 0; j < 3; ++j) ydot[layout.q(i, j)] = r.qdot[static_cast<std::size_t>(j)];
      ydot[layout.u(k)] = r.udot;
      ydot[layout.psi(k)] = r.psidot;
    }
  };

  // The witnesses, evaluated in one pass: the holders' u once for the FC-surfaces, one
  // clearance query, and the holding force's LP only for a bounded slide.
  const std::vector<FcSurface> surfaces = fc_surfaces(static_cast<int>(spec.holders.size()));
  std::vector<std::size_t> holder_slots;  // each holder's k in layout.touching
  for (std::size_t k = 0; k < layout.touching.size(); ++k)
    if (layout.touching[k] != slider_finger) holder_slots.push_back(k);
  FINGERGAIT_DEMAND(holder_slots.size() == spec.holders.size());
  const std::optional<double> max_force =
      slider ? slider->phase.max_holding_force : std::optional<double>();
  const std::vector<Witness> witnesses =
      witnesses_of(model, surfaces.size(), max_force.has_value());
  State scratch = state;
  ctx.forget_root_report();
  OdeRootFn g = [&](double t, std::span<const double> y, std::span<double> out) {
    FINGERGAIT_DEMAND(out.size() == witnesses.size());
    std::vector<double> u(holder_slots.size());
    for (std::size_t h = 0; h < holder_slots.size(); ++h) u[h] = y[layout.u(holder_slots[h])];
    layout.unpack(y, scratch);
    const ClearanceReport c = ctx.checker.check(scratch.X_WO, scratch.q, touching_mask(scratch));
    traj.clearance_queries += c.queries;
    ctx.remember_root_report(scratch, c);
    for (std::size_t i = 0; i < witnesses.size(); ++i) {
      const Witness& w = witnesses[i];
      switch (w.kind) {
        case Witness::Kind::fc_surface:
          out[i] = evaluate(surfaces[w.surface], curve, model.mu, u);
          break;
        case Witness::Kind::clearance:
          out[i] = c.clearance - model.clearance_threshold;
          break;
        case Witness::Kind::joint_limit: {
          const double q = y[layout.q(static_cast<std::size_t>(w.finger), w.joint)];
          out[i] = w.upper ? w.limit - q : q - w.limit;
          break;
        }
        case Witness::Kind::holding_force: {
          const double force = slider->holding_force(scratch, spec.holders, t);
          out[i] = std::isfinite(force) ? *max_force - force : -*max_force;
          break;
        }
      }
    }
  };

  std::optional<OdeIntegrator> ode;
  try {
    ode.emplace(rhs, t0, y0, model.integrator, t_end);
    ode->set_roots(static_cast<int>(witnesses.size()), g);
  } catch (const CvodeError& e) {
    throw RunError(t0, ctx.phase, FailureKind::solver, std::string("CVODE: ") + e.what());
  }
  const ClearanceReport& start = ctx.clearance_now();
  if (start.clearance <= model.clearance_threshold)
    ctx.fail(FailureKind::interference,
             what + " starts with clearance " + format_double(start.clearance) +
                 " at or below the threshold (" + to_string(start.closest) + ")");
  ctx.log_row(kind, at_start, start.clearance, slider);

  PhaseRecord& rec = traj.phases.back();
  const auto record_progress = [&] {
    rec.t_end = state.t;
    rec.rotation = state.X_WO.theta - spec.object.X_WO0.theta;
    rec.translation = state.X_WO.p - (spec.roll.center +
                                      rotate(rec.rotation, spec.object.X_WO0.p - spec.roll.center));
  };
  const auto over_bound = [&] {
    return max_force && !(*traj.rows.back().holding_force <= *max_force);
  };
  const auto account = [&] {
    traj.steps += ode->num_steps();
    traj.rhs_evals += ode->num_rhs_evals();
  };
  std::optional<Event> ended;
  // A slide whose holders need more than max_holding_force from the start ends there.
  if (over_bound()) ended = ctx.event(EventKind::holding_force);
  while (!ended) {
    ctx.check_stop();
    if (ode->num_steps() >= model.integrator.max_steps) {
      account();
      ctx.fail(FailureKind::solver, "CVODE: too much work: integrator.max_steps = " +
                                        std::to_string(model.integrator.max_steps) +
                                        " steps taken in this " + what +
                                        " before t = " + format_double(t_end));
    }
    StepResult r;
    try {
      r = ode->step(t_end);
    } catch (const RunError& e) {
      // From the right-hand side at a trial time: the run ends at the last accepted step.
      account();
      ctx.fail(e.kind(), std::string(e.what()) + " (rates at t = " + format_double(e.t()) + ")");
    } catch (const CvodeError& e) {
      account();
      ctx.fail(FailureKind::solver, std::string("CVODE: ") + e.what());
    }
    state.t = r.t;
    layout.unpack(ode->y(), state);
    if (slider) slider->slip = ode->y()[layout.slip_index];
    ctx.log_row(kind, at_start, ctx.clearance_now().clearance, slider);
    record_progress();
    const TrajectoryRow& row = traj.rows.back();
    if (r.status == StepStatus::root) {
      const std::vector<int> found = ode->roots_found();
      FINGERGAIT_DEMAND(found.size() == witnesses.size());
      for (std::size_t i = 0; i < witnesses.size() && !ended; ++i)
        if (found[i] != 0) ended = event_of(witnesses[i], found[i], row, ctx.last_clearance());
    }
    // Between two of the witnesses' sign checks.
    if (!ended && !row.fc) ended = ctx.event(EventKind::fc_lost);
    if (!ended && over_bound()) ended = ctx.event(EventKind::holding_force);
    if (!ended && r.status == StepStatus::stop_time) ended = ctx.event(EventKind::end);
  }
  record_progress();
  account();
  traj.events.push_back(*ended);
  return *ended;
}

void fail_unfinished(const PhaseContext& ctx, const MotionSpec& spec, const Event& event,
                     const std::string& what_and_progress, double epsilon_at_start) {
  const Trajectory& traj = ctx.trajectory;
  FINGERGAIT_DEMAND(event.kind != EventKind::end && !traj.rows.empty());
  const TrajectoryRow& last = traj.rows.back();
  FailureKind failure = FailureKind::interference;
  std::string why;
  switch (event.kind) {
    case EventKind::fc_lost: {
      failure = FailureKind::force_closure;
      const double eps_before =
          traj.rows.size() >= 2 && traj.rows[traj.rows.size() - 2].phase == ctx.phase
              ? traj.rows[traj.rows.size() - 2].epsilon
              : epsilon_at_start;
      why = (spec.slider ? "holders " : "contacts ") + contact_list(ctx.state, spec.holders) +
            " are no longer force-closure (ε was " + format_significant(eps_before, 4) + ")";
      break;
    }
    case EventKind::holding_force:
      FINGERGAIT_DEMAND(spec.slider && spec.slider->phase.max_holding_force);
      failure = FailureKind::force_closure;
      why = "the normal force the holders need to balance the slider reached max_holding_force " +
            format_double(*spec.slider->phase.max_holding_force) + " (" +
            format_significant(*last.holding_force, 4) + ")";
      break;
    case EventKind::clearance:
      why = "clearance " + to_string(event.pair) + " " + format_significant(last.clearance, 4);
      break;
    case EventKind::joint_limit:
      failure = FailureKind::joint_limit;
      why = "finger " + std::to_string(event.finger + 1) + " joint " +
            std::to_string(event.joint + 1) + " reached its limit";
      break;
    default:
      FINGERGAIT_UNREACHABLE("an event a rolling motion does not raise");
  }
  ctx.fail(failure, what_and_progress + ": " + why);
}

}  // namespace fingergait::sim::internal
