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
#include "fingergait/sim/hand.h"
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
      if (const auto l = joint_range(model.fingers[i], static_cast<std::size_t>(j))) {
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

// One integration of a rolling motion: its state vector, right-hand side, witnesses and the
// loop over CVODE's steps (integrate_motion).
class Integration {
 public:
  Integration(PhaseContext& ctx, const MotionSpec& spec)
      : ctx_(ctx),
        spec_(spec),
        model_(ctx.model),
        slider_(spec.slider),
        kind_(spec.slider ? PhaseKind::slide : PhaseKind::roll),
        slider_finger_(spec.slider ? spec.slider->phase.finger : -1),
        t_end_(ctx.state.t + spec.roll.duration),
        at_start_(ctx.state.contacts),
        max_force_(spec.slider ? spec.slider->phase.max_holding_force : std::optional<double>()),
        scratch_(ctx.state) {
    // The phase's state on entry: its record pushed, a slider in contact, the holders
    // touching.
    const State& s = ctx.state;
    FINGERGAIT_DEMAND(!ctx.trajectory.phases.empty() && ctx.trajectory.phases.back().kind == kind_);
    FINGERGAIT_DEMAND(!slider_ || s.contacts[static_cast<std::size_t>(slider_finger_)].touching);
    for (const int h : spec.holders)
      FINGERGAIT_DEMAND(h != slider_finger_ && s.contacts[static_cast<std::size_t>(h)].touching);
    layout_.fingers = model_.fingers.size();
    layout_.touching = touching_fingers(s);
    layout_.contact_offset = 3 + 3 * layout_.fingers;
    layout_.slip_index = layout_.contact_offset + 2 * layout_.touching.size();
    for (std::size_t k = 0; k < layout_.touching.size(); ++k)
      if (layout_.touching[k] != slider_finger_) holder_slots_.push_back(k);
    FINGERGAIT_DEMAND(holder_slots_.size() == spec.holders.size());
    surfaces_ = fc_surfaces(static_cast<int>(spec.holders.size()));
    witnesses_ = witnesses_of(model_, surfaces_.size(), max_force_.has_value());
  }

  Event run();

 private:
  // The state's rates at t: the object's twist, and each touching finger's joint and contact
  // rates, rolling (the slider: sliding) on it.
  void rates(double t, std::span<const double> y, std::span<double> ydot) const;
  // The witnesses at t, evaluated in one pass: the holders' u once for the FC-surfaces, one
  // clearance query (remembered for the row of the step CVODE returns), and the holding
  // force's LP only for a bounded slide.
  void roots(double t, std::span<const double> y, std::span<double> out);
  // What ended the motion at the step just logged, if anything: the first witness whose
  // crossing is an event, else a loss of force closure or a holding force over its bound
  // between two sign checks, else the motion's end.
  std::optional<Event> ended_at(const StepResult& r, const std::vector<int>& found) const;
  // The phase record's time and achieved motion, up to the current state.
  void record_progress();
  // The largest joint speed |q̇_ij| of the touching fingers at (t, y): the others are still.
  double joint_speed(double t, std::span<const double> y) const;
  // The event of a row past a limit (sim/load.h: past_limit): a finger's limit or a load not
  // held is a load_limit event naming it, the slide's max_holding_force a holding_force event.
  Event limit_event(const PastLimit& past) const {
    if (past.limit == PastLimit::Limit::holding) return ctx_.event(EventKind::holding_force);
    Event e = ctx_.event(EventKind::load_limit);
    e.cause = past.why;
    return e;
  }
  void account(const OdeIntegrator& ode) const {
    ctx_.trajectory.steps += ode.num_steps();
    ctx_.trajectory.rhs_evals += ode.num_rhs_evals();
  }

  PhaseContext& ctx_;
  const MotionSpec& spec_;
  const Model& model_;
  Slide* const slider_;
  const PhaseKind kind_;
  const int slider_finger_;
  const double t_end_;
  const std::vector<Contact> at_start_;
  const std::optional<double> max_force_;
  Layout layout_;
  std::vector<std::size_t> holder_slots_;  // each holder's k in layout_.touching
  std::vector<FcSurface> surfaces_;
  std::vector<EdgeWrenches> wrenches_;  // roots()'s scratch: each holder's edge wrenches
  std::vector<Witness> witnesses_;
  State scratch_;  // the state the root functions evaluate
};

void Integration::rates(double t, std::span<const double> y, std::span<double> ydot) const {
  const Curve& curve = *model_.curve;
  const Twist2 V = spec_.object.twist(t);
  const Pose2 X{Vec2(y[0], y[1]), y[2]};
  ydot[0] = V.v.x();
  ydot[1] = V.v.y();
  ydot[2] = V.omega;
  std::fill(ydot.begin() + 3, ydot.end(), 0.0);
  for (std::size_t k = 0; k < layout_.touching.size(); ++k) {
    const auto i = static_cast<std::size_t>(layout_.touching[k]);
    const std::array<double, 3> q{y[layout_.q(i, 0)], y[layout_.q(i, 1)], y[layout_.q(i, 2)]};
    const double u = y[layout_.u(k)];
    RollingRates r;
    try {
      if (layout_.touching[k] == slider_finger_) {
        const SlidingRates sr = sliding_rates(model_.fingers[i], q, curve, u, slider_->path.udot(t),
                                              X, V, spec_.roll.rolling_weight);
        r = RollingRates{sr.qdot, sr.udot, sr.psidot};
        ydot[layout_.slip_index] = sr.v_t;
      } else {
        r = rolling_rates(model_.fingers[i], q, curve, u, X, V, spec_.roll.rolling_weight);
      }
    } catch (const RollingSingularity& e) {
      throw RunError(t, ctx_.phase,
                     e.kind() == RollingSingularity::Kind::contact
                         ? FailureKind::singular_contact
                         : FailureKind::kinematic_singularity,
                     "finger " + std::to_string(i + 1) + ": " + e.what());
    }
    // contact::ContactEquationError, a broken contract of the contact equations (κ_f + κ_o ≤ 0
    // is caught above as a singular contact), is a bug: it propagates, never a run failure.
    for (int j = 0; j < 3; ++j) ydot[layout_.q(i, j)] = r.qdot[static_cast<std::size_t>(j)];
    ydot[layout_.u(k)] = r.udot;
    ydot[layout_.psi(k)] = r.psidot;
  }
}

void Integration::roots(double t, std::span<const double> y, std::span<double> out) {
  FINGERGAIT_DEMAND(out.size() == witnesses_.size());
  // Each holder's edge wrenches once, for all C(2n, 3) surfaces.
  wrenches_.resize(holder_slots_.size());
  for (std::size_t h = 0; h < holder_slots_.size(); ++h)
    wrenches_[h] = edge_wrenches(*model_.curve, y[layout_.u(holder_slots_[h])], model_.mu);
  layout_.unpack(y, scratch_);
  const ClearanceReport c = ctx_.checker.check(scratch_.X_WO, scratch_.q, touching_mask(scratch_));
  ctx_.trajectory.clearance_queries += c.queries;
  ctx_.remember_root_report(scratch_, c);
  for (std::size_t i = 0; i < witnesses_.size(); ++i) {
    const Witness& w = witnesses_[i];
    switch (w.kind) {
      case Witness::Kind::fc_surface:
        out[i] = evaluate(surfaces_[w.surface], wrenches_);
        break;
      case Witness::Kind::clearance:
        out[i] = c.clearance - model_.clearance_threshold;
        break;
      case Witness::Kind::joint_limit: {
        const double q = y[layout_.q(static_cast<std::size_t>(w.finger), w.joint)];
        out[i] = w.upper ? w.limit - q : q - w.limit;
        break;
      }
      case Witness::Kind::holding_force: {
        const double force = slider_->holding_force(scratch_, spec_.holders, t);
        out[i] = std::isfinite(force) ? *max_force_ - force : -*max_force_;
        break;
      }
    }
  }
}

std::optional<Event> Integration::ended_at(const StepResult& r,
                                           const std::vector<int>& found) const {
  const TrajectoryRow& row = ctx_.trajectory.rows.back();
  if (r.status == StepStatus::root) {
    FINGERGAIT_DEMAND(found.size() == witnesses_.size());
    for (std::size_t i = 0; i < witnesses_.size(); ++i)
      if (found[i] != 0)
        if (std::optional<Event> e = event_of(witnesses_[i], found[i], row, ctx_.last_clearance()))
          return e;
  }
  if (!row.fc) return ctx_.event(EventKind::fc_lost);
  if (row.past_limit) return limit_event(*row.past_limit);
  if (r.status == StepStatus::stop_time) return ctx_.event(EventKind::end);
  return std::nullopt;
}

void Integration::record_progress() {
  const State& s = ctx_.state;
  PhaseRecord& rec = ctx_.trajectory.phases.back();
  const Vec2 c = spec_.roll.center;
  rec.t_end = s.t;
  rec.rotation = s.X_WO.theta - spec_.object.X_WO0.theta;
  rec.translation = s.X_WO.p - (c + rotate(rec.rotation, spec_.object.X_WO0.p - c));
}

double Integration::joint_speed(double t, std::span<const double> y) const {
  std::vector<double> ydot(y.size());
  rates(t, y, ydot);
  double fastest = 0.0;
  for (const int f : layout_.touching)
    for (int j = 0; j < 3; ++j)
      fastest = std::max(fastest, std::abs(ydot[layout_.q(static_cast<std::size_t>(f), j)]));
  return fastest;
}

Event Integration::run() {
  State& state = ctx_.state;
  const std::string what(to_string(kind_));
  const std::vector<double> y0 = layout_.pack(state, slider_ != nullptr);
  std::optional<OdeIntegrator> ode;
  ctx_.forget_root_report();
  try {
    ode.emplace(
        [this](double t, std::span<const double> y, std::span<double> ydot) { rates(t, y, ydot); },
        state.t, y0, model_.integrator, t_end_);
    ode->set_roots(
        static_cast<int>(witnesses_.size()),
        [this](double t, std::span<const double> y, std::span<double> out) { roots(t, y, out); });
  } catch (const CvodeError& e) {
    ctx_.fail(FailureKind::solver, std::string("CVODE: ") + e.what());
  }
  const ClearanceReport& start = ctx_.clearance_now();
  if (start.clearance <= model_.clearance_threshold)
    ctx_.fail(FailureKind::interference,
              what + " starts with clearance " + format_double(start.clearance) +
                  " at or below the threshold (" + to_string(start.closest) + ")");
  ctx_.log_row(kind_, at_start_, start.clearance, slider_);
  record_progress();
  ctx_.trajectory.phases.back().joint_speed_first = joint_speed(state.t, y0);

  std::optional<Event> ended;
  // A motion whose fingers start past the hand's limits against a load, or a slide whose
  // holders need more than max_holding_force from the start, ends there.
  if (const std::optional<PastLimit>& past = ctx_.trajectory.rows.back().past_limit)
    ended = limit_event(*past);
  while (!ended) {
    ctx_.check_stop();
    if (ode->num_steps() >= model_.integrator.max_steps) {
      account(*ode);
      ctx_.fail(FailureKind::solver, "CVODE: too much work: integrator.max_steps = " +
                                         std::to_string(model_.integrator.max_steps) +
                                         " steps taken in this " + what +
                                         " before t = " + format_double(t_end_));
    }
    StepResult r;
    try {
      r = ode->step(t_end_);
    } catch (const RunError& e) {
      // From the right-hand side at a trial time: the run ends at the last accepted step.
      account(*ode);
      ctx_.fail(e.kind(), std::string(e.what()) + " (rates at t = " + format_double(e.t()) + ")");
    } catch (const CvodeError& e) {
      account(*ode);
      ctx_.fail(FailureKind::solver, std::string("CVODE: ") + e.what());
    }
    state.t = r.t;
    layout_.unpack(ode->y(), state);
    if (slider_) slider_->slip = ode->y()[layout_.slip_index];
    ctx_.log_row(kind_, at_start_, ctx_.clearance_now().clearance, slider_);
    record_progress();
    ended = ended_at(r, r.status == StepStatus::root ? ode->roots_found() : std::vector<int>());
  }
  account(*ode);
  ctx_.trajectory.phases.back().joint_speed_last =
      ode->num_steps() == 0 ? ctx_.trajectory.phases.back().joint_speed_first
                            : joint_speed(state.t, ode->y());
  ctx_.trajectory.events.push_back(*ended);
  return *ended;
}

}  // namespace

Event integrate_motion(PhaseContext& ctx, const MotionSpec& spec) {
  return Integration(ctx, spec).run();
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
    case EventKind::load_limit:
      failure = FailureKind::load_limit;
      why = event.cause;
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
