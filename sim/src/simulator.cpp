#include "fingergait/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "fingergait/contact/contact_equations.h"
#include "fingergait/core/error.h"
#include "fingergait/core/fc_surface.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/placement.h"
#include "fingergait/sim/rolling.h"
#include "gait.h"
#include "slide.h"
#include "sundials.h"

namespace fingergait::sim {
namespace {

// One phase of a run, from a given state into a given trajectory.
class Runner {
 public:
  Runner(const Model& model, const InterferenceChecker& checker, const RunControl& control,
         State& state, Trajectory& trajectory, int phase)
      : model_(model),
        checker_(checker),
        control_(control),
        state_(state),
        traj_(trajectory),
        phase_(phase) {}

  // Runs `phase`; a failure is thrown as RunError.
  void run(const Phase& phase) {
    check_stop();
    if (const auto* roll = std::get_if<RollPhase>(&phase))
      run_roll(*roll, nullptr);
    else if (const auto* slide = std::get_if<SlidePhase>(&phase))
      run_roll(RollPhase{slide->rotation, slide->center, slide->translation, slide->duration,
                         slide->rolling_weight, slide->until},
               slide);
    else
      run_gait(std::get<GaitPhase>(phase));
  }

 private:
  // One logged row for the current state. In a slide the grasp figures are the holders'.
  void log_row(PhaseKind kind, const std::vector<Contact>& at_start, double clearance) {
    TrajectoryRow row;
    row.t = state_.t;
    row.phase = phase_;
    row.kind = kind;
    row.X_WO = state_.X_WO;
    row.q = state_.q;
    row.contacts = state_.contacts;
    row.slip.assign(state_.contacts.size(), 0.0);
    State holders_only = state_;
    if (kind == PhaseKind::slide) {
      const auto f = static_cast<std::size_t>(slider_.phase->finger);
      holders_only.contacts[f].touching = false;
      row.slip[f] = slider_.rates(state_, state_.t).v_t;
      row.holding_force = slider_.holding_force(state_, touching_fingers(holders_only), state_.t);
    }
    const GraspReport g = grasp_report(model_, holders_only);
    row.fc = g.fc;
    row.modes = g.modes;
    row.epsilon = g.epsilon;
    row.clearance = clearance;
    for (std::size_t i = 0; i < state_.contacts.size(); ++i)
      if (state_.contacts[i].touching)
        row.residual =
            std::max(row.residual,
                     contact_residual(model_.fingers[i], state_.q[i], *model_.curve, state_.X_WO,
                                      state_.contacts[i], at_start[i],
                                      kind == PhaseKind::slide &&
                                              i == static_cast<std::size_t>(slider_.phase->finger)
                                          ? slider_.slip
                                          : 0.0));
    traj_.rows.push_back(std::move(row));
  }

  // The clearance of the current state; the root function's report when it was computed
  // for this very state (CVODE evaluates the roots at the step it returns).
  double clearance_now() {
    if (root_report_ && root_state_.X_WO.p == state_.X_WO.p &&
        root_state_.X_WO.theta == state_.X_WO.theta && root_state_.q == state_.q &&
        touching_mask(root_state_) == touching_mask(state_)) {
      last_closest_ = root_report_->closest;
      return root_report_->clearance;
    }
    const std::vector<bool> t = touching_mask(state_);
    const ClearanceReport c = checker_.check(state_.X_WO, state_.q, t);
    traj_.clearance_queries += c.queries;
    last_closest_ = c.closest;
    return c.clearance;
  }

  // A roll, or with `slide` a slide: the same motion of the object, on which the holders
  // (every touching finger but the slider) roll while the slider slides.
  void run_roll(const RollPhase& roll, const SlidePhase* slide) {
    const PhaseKind kind = slide ? PhaseKind::slide : PhaseKind::roll;
    const std::string what = slide ? "slide" : "roll";
    const double t0 = state_.t, t_end = t0 + roll.duration;
    traj_.phases.push_back({kind, t0, t_end, slide ? slide->finger : -1, {}, 0.0, Vec2::Zero()});
    const std::vector<int> touching = touching_fingers(state_);
    std::vector<int> holders = touching;
    State holders_state = state_;
    if (slide) {
      const auto f = static_cast<std::size_t>(slide->finger);
      if (!state_.contacts[f].touching)
        throw RunError(t0, phase_, FailureKind::unreachable,
                       "finger " + std::to_string(f + 1) + " cannot slide: it is not in contact");
      std::erase(holders, slide->finger);
      holders_state.contacts[f].touching = false;
    }
    const GraspReport g0 = grasp_report(model_, holders_state);
    if (!g0.fc)
      throw RunError(t0, phase_, FailureKind::force_closure,
                     what + " starts without force closure of the " +
                         (slide ? "holders " : "contacts ") + contact_list(state_, holders));
    const ObjectMotion motion{state_.X_WO,   t0,          roll.duration,
                              roll.rotation, roll.center, roll.translation};
    if (slide) {
      const double u0 = state_.contacts[static_cast<std::size_t>(slide->finger)].u;
      slider_ = internal::Slide{&model_, slide,
                                ContactPath{u0, slide_end(u0, slide->u), t0, slide->duration},
                                &motion, 0.0};
    }
    const std::vector<Contact> at_start = state_.contacts;
    const std::size_t n = model_.fingers.size();

    // y = [x, y, θ, q (finger-major), (u, ψ) of each finger in touch].
    std::vector<double> y0{state_.X_WO.p.x(), state_.X_WO.p.y(), state_.X_WO.theta};
    for (const auto& q : state_.q) y0.insert(y0.end(), q.begin(), q.end());
    for (const int i : touching) {
      y0.push_back(state_.contacts[static_cast<std::size_t>(i)].u);
      y0.push_back(state_.contacts[static_cast<std::size_t>(i)].psi);
    }
    // A slide's last component: the slip δ = ∫ v_t dt.
    const std::size_t slip_index = y0.size();
    if (slide) y0.push_back(0.0);
    const std::size_t contact_offset = 3 + 3 * n;
    auto unpack = [&](std::span<const double> y, State& s) {
      s.X_WO = Pose2{Vec2(y[0], y[1]), y[2]};
      for (std::size_t i = 0; i < n; ++i) s.q[i] = {y[3 + 3 * i], y[4 + 3 * i], y[5 + 3 * i]};
      for (std::size_t k = 0; k < touching.size(); ++k) {
        Contact& c = s.contacts[static_cast<std::size_t>(touching[k])];
        c.u = y[contact_offset + 2 * k];
        c.psi = y[contact_offset + 2 * k + 1];
      }
    };

    const Curve& curve = *model_.curve;
    OdeRhs rhs = [&](double t, std::span<const double> y, std::span<double> ydot) {
      const Twist2 V = motion.twist(t);
      const Pose2 X{Vec2(y[0], y[1]), y[2]};
      ydot[0] = V.v.x();
      ydot[1] = V.v.y();
      ydot[2] = V.omega;
      std::fill(ydot.begin() + 3, ydot.end(), 0.0);
      for (std::size_t k = 0; k < touching.size(); ++k) {
        const auto i = static_cast<std::size_t>(touching[k]);
        const std::array<double, 3> q{y[3 + 3 * i], y[4 + 3 * i], y[5 + 3 * i]};
        const double u = y[contact_offset + 2 * k];
        RollingRates r;
        try {
          if (slide && touching[k] == slide->finger) {
            const SlidingRates sr = sliding_rates(model_.fingers[i], q, curve, u,
                                                  slider_.path.udot(t), X, V, roll.rolling_weight);
            r = RollingRates{sr.qdot, sr.udot, sr.psidot};
            ydot[slip_index] = sr.v_t;
          } else {
            r = rolling_rates(model_.fingers[i], q, curve, u, X, V, roll.rolling_weight);
          }
        } catch (const RollingSingularity& e) {
          throw RunError(t, phase_,
                         e.kind() == RollingSingularity::Kind::contact
                             ? FailureKind::singular_contact
                             : FailureKind::kinematic_singularity,
                         "finger " + std::to_string(i + 1) + ": " + e.what());
        } catch (const contact::ContactEquationError& e) {
          throw RunError(t, phase_, FailureKind::solver,
                         "finger " + std::to_string(i + 1) + ": " + e.what());
        }
        for (int j = 0; j < 3; ++j)
          ydot[3 + 3 * i + static_cast<std::size_t>(j)] = r.qdot[static_cast<std::size_t>(j)];
        ydot[contact_offset + 2 * k] = r.udot;
        ydot[contact_offset + 2 * k + 1] = r.psidot;
      }
    };

    // Root functions: the FC-surfaces of the holders (the contacts in touch, in a roll), the
    // clearance margin, the joint-limit margins and, for a slide with max_holding_force,
    // the holding-force margin.
    const std::vector<FcSurface> surfaces = fc_surfaces(static_cast<int>(holders.size()));
    std::vector<std::size_t> holder_slots;  // each holder's k in touching
    for (std::size_t k = 0; k < touching.size(); ++k)
      if (!slide || touching[k] != slide->finger) holder_slots.push_back(k);
    struct Limit {
      std::size_t finger;
      int joint;
      bool upper;
      double value;
    };
    std::vector<Limit> limits;
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < 3; ++j)
        if (const auto& l = model_.fingers[i].limits[static_cast<std::size_t>(j)]) {
          limits.push_back({i, j, false, l->lower});
          limits.push_back({i, j, true, l->upper});
        }
    const std::size_t clearance_root = surfaces.size();
    const std::size_t force_root = clearance_root + 1 + limits.size();
    const std::optional<double> max_force = slide ? slide->max_holding_force : std::nullopt;
    const int roots = static_cast<int>(force_root + (max_force ? 1 : 0));
    State scratch = state_;
    root_report_.reset();
    OdeRootFn g = [&](double t, std::span<const double> y, std::span<double> out) {
      std::vector<double> u(holder_slots.size());
      for (std::size_t h = 0; h < holder_slots.size(); ++h)
        u[h] = y[contact_offset + 2 * holder_slots[h]];
      for (std::size_t s = 0; s < surfaces.size(); ++s)
        out[s] = evaluate(surfaces[s], curve, model_.mu, u);
      unpack(y, scratch);
      const ClearanceReport c = checker_.check(scratch.X_WO, scratch.q, touching_mask(scratch));
      traj_.clearance_queries += c.queries;
      root_state_ = scratch;
      root_report_ = c;
      out[clearance_root] = c.clearance - model_.clearance_threshold;
      for (std::size_t l = 0; l < limits.size(); ++l) {
        const double q = y[3 + 3 * limits[l].finger + static_cast<std::size_t>(limits[l].joint)];
        out[clearance_root + 1 + l] = limits[l].upper ? limits[l].value - q : q - limits[l].value;
      }
      if (max_force) {
        const double force = slider_.holding_force(scratch, holders, t);
        out[force_root] = std::isfinite(force) ? *max_force - force : -*max_force;
      }
    };

    std::optional<OdeIntegrator> ode;
    try {
      ode.emplace(rhs, t0, y0, model_.integrator, t_end);
      ode->set_roots(roots, g);
    } catch (const CvodeError& e) {
      throw RunError(t0, phase_, FailureKind::solver, std::string("CVODE: ") + e.what());
    }
    const double clearance0 = clearance_now();
    if (clearance0 <= model_.clearance_threshold)
      throw RunError(t0, phase_, FailureKind::interference,
                     what + " starts with clearance " + format_double(clearance0) +
                         " at or below the threshold (" + last_closest_ + ")");
    log_row(kind, at_start, clearance0);

    std::string cause;
    // A slide whose holders need more than max_holding_force from the start ends there.
    if (max_force && !(*traj_.rows.back().holding_force <= *max_force)) cause = "holding_force";
    const auto account = [&] {
      traj_.steps += ode->num_steps();
      traj_.rhs_evals += ode->num_rhs_evals();
    };
    while (cause.empty()) {
      check_stop();
      if (ode->num_steps() >= model_.integrator.max_steps) {
        account();
        throw RunError(state_.t, phase_, FailureKind::solver,
                       "CVODE: too much work: integrator.max_steps = " +
                           std::to_string(model_.integrator.max_steps) + " steps taken in this " +
                           what + " before t = " + format_double(t_end));
      }
      StepResult r;
      try {
        r = ode->step(t_end);
      } catch (const RunError& e) {
        // From the right-hand side at a trial time: the run ends at the last accepted step.
        account();
        throw RunError(state_.t, phase_, e.kind(),
                       std::string(e.what()) + " (rates at t = " + format_double(e.t()) + ")");
      } catch (const CvodeError& e) {
        account();
        throw RunError(state_.t, phase_, FailureKind::solver, std::string("CVODE: ") + e.what());
      }
      state_.t = r.t;
      unpack(ode->y(), state_);
      if (slide) slider_.slip = ode->y()[slip_index];
      const double clearance = clearance_now();
      log_row(kind, at_start, clearance);
      const bool fc = traj_.rows.back().fc;
      const bool over = max_force && !(*traj_.rows.back().holding_force <= *max_force);
      if (r.status == StepStatus::root) {
        const std::vector<int> found = ode->roots_found();
        for (std::size_t s = 0; s < surfaces.size() && cause.empty(); ++s)
          if (found[s] != 0 && !fc) cause = "fc_lost";
        if (cause.empty() && found[clearance_root] < 0) cause = "clearance: " + last_closest_;
        for (std::size_t l = 0; l < limits.size() && cause.empty(); ++l)
          if (found[clearance_root + 1 + l] != 0)
            cause = "joint_limit: finger " + std::to_string(limits[l].finger + 1) + " joint " +
                    std::to_string(limits[l].joint + 1);
        if (cause.empty() && max_force && found[force_root] < 0) cause = "holding_force";
      }
      if (cause.empty() && !fc) cause = "fc_lost";  // between root functions' sign checks
      if (cause.empty() && over) cause = "holding_force";
      if (cause.empty() && r.status == StepStatus::stop_time) cause = "end";
    }
    traj_.events.push_back({state_.t, phase_, cause});
    PhaseRecord& rec = traj_.phases.back();
    rec.t_end = state_.t;
    rec.stopped_by = cause;
    rec.rotation = state_.X_WO.theta - motion.X_WO0.theta;
    rec.translation =
        state_.X_WO.p - (roll.center + rotate(rec.rotation, motion.X_WO0.p - roll.center));
    account();
    if (cause == "end" || roll.until == RollPhase::Until::event) return;

    // The commanded motion had to be completed: say how far it got and what stopped it.
    FailureKind failure = FailureKind::interference;
    std::string why;
    if (cause == "fc_lost") {
      failure = FailureKind::force_closure;
      const double eps_before =
          traj_.rows.size() >= 2 && traj_.rows[traj_.rows.size() - 2].phase == phase_
              ? traj_.rows[traj_.rows.size() - 2].epsilon
              : g0.epsilon;
      why = (slide ? "holders " : "contacts ") + contact_list(state_, holders) +
            " are no longer force-closure (ε was " + format_significant(eps_before, 4) + ")";
    } else if (cause == "holding_force") {
      failure = FailureKind::force_closure;
      why = "the normal force the holders need to balance the slider reached max_holding_force " +
            format_double(*max_force) + " (" +
            format_significant(*traj_.rows.back().holding_force, 4) + ")";
    } else if (cause.starts_with("clearance")) {
      why = "clearance " + last_closest_ + " " + format_significant(traj_.rows.back().clearance, 4);
    } else {
      failure = FailureKind::joint_limit;
      why = cause.substr(std::string_view("joint_limit: ").size()) + " reached its limit";
    }
    const std::string progress =
        slide ? "of finger " + std::to_string(slide->finger + 1) + " stopped at u = " +
                    format_significant(state_.contacts[static_cast<std::size_t>(slide->finger)].u,
                                       4) +
                    " of " + format_significant(slide->u, 4)
              : "stopped at " + roll_progress(roll, rec, state_.t - t0);
    throw RunError(state_.t, phase_, failure, what + " " + progress + ": " + why);
  }

  // How far a roll got, in words: the rotation when it turns, else the translation, else
  // the time.
  static std::string roll_progress(const RollPhase& roll, const PhaseRecord& rec, double elapsed) {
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

  void run_gait(const GaitPhase& gait) {
    const double t0 = state_.t;
    const auto fi = static_cast<std::size_t>(gait.finger);
    traj_.phases.push_back(
        {PhaseKind::gait, t0, t0 + gait.duration, gait.finger, {}, 0.0, Vec2::Zero()});
    const std::vector<Contact> at_start = state_.contacts;
    const GaitOutcome outcome = plan_gait(model_, checker_, state_, gait);
    traj_.clearance_queries += outcome.clearance_queries;
    if (!outcome.motion) throw RunError(t0, phase_, outcome.kind, outcome.cause);
    const GaitMotion& motion = *outcome.motion;

    // The finger is in the air from the first sample to the last, where it lands.
    state_.contacts[fi].touching = false;
    traj_.events.push_back({t0, phase_,
                            (at_start[fi].touching ? "lift finger " : "move finger ") +
                                std::to_string(gait.finger + 1)});
    const std::size_t n = motion.q.size();
    for (std::size_t k = 0; k < n; ++k) {
      check_stop();
      state_.t = t0 + gait.duration * static_cast<double>(k + 1) / static_cast<double>(n);
      state_.q[fi] = motion.q[k];
      std::vector<Contact> start_now = at_start;
      if (k + 1 == n && motion.landing) {
        state_.contacts[fi] = *motion.landing;
        start_now[fi] = *motion.landing;
      }
      log_row(PhaseKind::gait, start_now, motion.clearance[k]);
    }
    traj_.events.push_back(
        {state_.t, phase_,
         (motion.landing ? "place finger " : "park finger ") + std::to_string(gait.finger + 1)});
    traj_.phases.back().t_end = state_.t;
    traj_.phases.back().stopped_by = "end";
  }

  // Ends the run at this point when the caller asked it to stop.
  void check_stop() const {
    if (!control_.stop) return;
    if (std::optional<std::string> cause = control_.stop())
      throw RunError(state_.t, phase_, FailureKind::interrupted, *cause);
  }

  const Model& model_;
  const InterferenceChecker& checker_;
  const RunControl& control_;
  State& state_;
  Trajectory& traj_;
  int phase_ = 0;
  std::string last_closest_;
  internal::Slide slider_;  // during a slide
  // The root function's last clearance report and the state it was computed for.
  std::optional<ClearanceReport> root_report_;
  State root_state_;
};

}  // namespace

std::string_view to_string(FailureKind kind) {
  switch (kind) {
    case FailureKind::solver:
      return "solver";
    case FailureKind::singular_contact:
      return "singular_contact";
    case FailureKind::kinematic_singularity:
      return "kinematic_singularity";
    case FailureKind::unreachable:
      return "unreachable";
    case FailureKind::interference:
      return "interference";
    case FailureKind::force_closure:
      return "force_closure";
    case FailureKind::joint_limit:
      return "joint_limit";
    case FailureKind::interrupted:
      return "interrupted";
  }
  return "?";
}

RunError::RunError(double t, int phase, FailureKind kind, const std::string& cause)
    : std::runtime_error(cause), t_(t), phase_(phase), kind_(kind) {}

State initial_state(const Scenario& sc) {
  State s;
  s.t = 0.0;
  s.X_WO = sc.initial_pose;
  const std::size_t n = sc.model.fingers.size();
  s.q.resize(n);
  s.contacts.resize(n);
  auto unreachable = [&](std::size_t i) {
    return InputError(sc.source + ": initial.fingers[" + std::to_string(i) +
                      "]: the contact at u = " + format_double(*sc.initial[i].u) +
                      " is out of the finger's reach");
  };
  // Fingers with a given posture, and a first guess for the others (link 3 along the
  // inward normal), then the postures the engine chooses, each against the fingers placed
  // so far (placement.h).
  for (std::size_t i = 0; i < n; ++i) {
    const FingerPlacement& p = sc.initial[i];
    if (!p.u) {
      s.q[i] = *p.joints;
      continue;
    }
    FingerPlacement guess = p;
    guess.choose_phi3 = false;
    if (p.choose_phi3) {
      const Vec2 n_W = rotate(s.X_WO.theta, sc.model.curve->inward_normal(*p.u));
      guess.phi3 = std::atan2(n_W.y(), n_W.x());
    }
    const std::vector<Posture> placed =
        reachable_postures(sc.model, static_cast<int>(i), s.X_WO, *p.u, guess, Approach{});
    if (placed.empty() && !p.choose_phi3) throw unreachable(i);
    if (!placed.empty()) {
      s.q[i] = placed.front().q;
      s.contacts[i] = placed.front().contact;
    }
  }
  const InterferenceChecker checker(sc.model);
  for (std::size_t i = 0; i < n; ++i) {
    const FingerPlacement& p = sc.initial[i];
    if (!p.u || !p.choose_phi3) continue;
    const std::vector<bool> touching = touching_mask(s);
    const auto choice = choose_posture(sc.model, checker, s.X_WO, s.q, touching,
                                       static_cast<int>(i), *p.u, p, Approach{});
    if (!choice) throw unreachable(i);
    s.q[i] = choice->posture.q;
    s.contacts[i] = choice->posture.contact;
  }
  return s;
}

PhaseRunner::PhaseRunner(const Model& model) : model_(model), checker_(model) {}

std::optional<RunError> PhaseRunner::run(const Phase& phase, int index, State& state,
                                         Trajectory& trajectory, const RunControl& control) const {
  // The state is one of this model's: a finite pose, and a finite posture and contact per
  // finger.
  FINGERGAIT_DEMAND(state.q.size() == model_.fingers.size() &&
                    state.contacts.size() == model_.fingers.size());
  FINGERGAIT_DEMAND(std::isfinite(state.t) && state.X_WO.p.allFinite() &&
                    std::isfinite(state.X_WO.theta));
  for (std::size_t i = 0; i < state.q.size(); ++i) {
    FINGERGAIT_DEMAND(std::isfinite(state.q[i][0]) && std::isfinite(state.q[i][1]) &&
                      std::isfinite(state.q[i][2]));
    FINGERGAIT_DEMAND(std::isfinite(state.contacts[i].u) && std::isfinite(state.contacts[i].psi));
  }
  std::optional<RunError> failure;
  const std::size_t first_row = trajectory.rows.size();
  const std::size_t first_phase = trajectory.phases.size();
  try {
    Runner(model_, checker_, control, state, trajectory, index).run(phase);
  } catch (const RunError& e) {
    failure = e;
  }
  if (!failure) return failure;
  trajectory.events.push_back(
      {failure->t(), failure->phase(), std::string("failure: ") + failure->what()});
  // The failed phase ends where the run stopped; a roll's achieved motion is what its
  // rows show.
  if (trajectory.phases.size() > first_phase) {
    PhaseRecord& rec = trajectory.phases.back();
    rec.t_end = failure->t();
    if (rec.stopped_by.empty()) rec.stopped_by = std::string(to_string(failure->kind()));
    const auto* roll = std::get_if<RollPhase>(&phase);
    const auto* slide = std::get_if<SlidePhase>(&phase);
    if ((roll || slide) && trajectory.rows.size() > first_row && rec.rotation == 0.0) {
      const Vec2 center = roll ? roll->center : slide->center;
      const TrajectoryRow& from = trajectory.rows[first_row];
      const TrajectoryRow& to = trajectory.rows.back();
      rec.rotation = to.X_WO.theta - from.X_WO.theta;
      rec.translation = to.X_WO.p - (center + rotate(rec.rotation, from.X_WO.p - center));
    }
  }
  return failure;
}

RunResult run_scenario(const Scenario& scenario, const RunControl& control) {
  RunResult result;
  State state = initial_state(scenario);
  const PhaseRunner runner(scenario.model);
  Trajectory& traj = result.trajectory;
  for (std::size_t p = 0; p < scenario.phases.size() && !result.failure; ++p)
    result.failure = runner.run(scenario.phases[p], static_cast<int>(p), state, traj, control);
  summarise(traj, runner.checker());
  result.final_state = std::move(state);
  return result;
}

void summarise(Trajectory& traj, const InterferenceChecker& checker) {
  traj.max_residual = 0.0;
  traj.min_clearance = std::numeric_limits<double>::infinity();
  for (const TrajectoryRow& r : traj.rows) {
    traj.max_residual = std::max(traj.max_residual, r.residual);
    traj.min_clearance = std::min(traj.min_clearance, r.clearance);
  }
  traj.curve_deviation = checker.curve_deviation();
}

}  // namespace fingergait::sim
