#include "fingergait/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fingergait/core/error.h"
#include "fingergait/core/fc_surface.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/rolling.h"
#include "fingergait/sim/sundials.h"

namespace fingergait::sim {
namespace {


std::vector<int> touching_fingers(const State& s) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.contacts.size(); ++i)
    if (s.contacts[i].touching) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<bool> touching_mask(const State& s) {
  std::vector<bool> out;
  for (const Contact& c : s.contacts) out.push_back(c.touching);
  return out;
}

// The finger placement that puts finger i's tip on p_O(u) with link 3 along φ_3 and the
// elbow sign requested; empty when out of reach.
std::optional<std::pair<std::array<double, 3>, Contact>> place_on_object(
    const Model& model, int i, const Pose2& X_WO, double u, double phi3, int elbow) {
  const FingerModel& f = model.fingers[static_cast<std::size_t>(i)];
  const Vec2 n_W = rotate(X_WO.theta, model.curve->inward_normal(u));
  const Vec2 c_W = transform(X_WO, model.curve->point(u)) - f.tip_radius * n_W;
  for (const auto& q : inverse_kinematics(f, c_W, phi3)) {
    if ((q[1] >= 0 ? 1 : -1) != elbow) continue;
    Contact c{true, u, std::remainder(std::atan2(n_W.y(), n_W.x()) - phi3, kTwoPi)};
    return std::make_pair(q, c);
  }
  return std::nullopt;
}

// Force closure, contact modes and margin of the contacts in touch.
struct GraspReport {
  bool fc = false;
  std::vector<ContactMask> modes;  // over finger indices
  double epsilon = 0.0;
};

GraspReport grasp_report(const Model& model, const State& s) {
  const std::vector<int> t = touching_fingers(s);
  GraspReport g;
  if (t.size() < 2) return g;
  std::vector<double> u;
  for (const int i : t) u.push_back(s.contacts[static_cast<std::size_t>(i)].u);
  const std::vector<Wrench> w = grasp_map(*model.curve, u, model.mu);
  g.fc = force_closure(w);
  if (!g.fc) return g;
  for (const ContactMask m : fc_grasp_id(w)) {
    ContactMask fingers = 0;
    for (const int k : contacts_of(m)) fingers |= ContactMask{1} << t[static_cast<std::size_t>(k)];
    g.modes.push_back(fingers);
  }
  g.epsilon = epsilon_l1(w, model.curve->max_radius());
  return g;
}

std::string finger_list(const std::vector<int>& fingers) {
  std::string s = "{";
  for (std::size_t k = 0; k < fingers.size(); ++k)
    s += (k ? "," : "") + std::to_string(fingers[k] + 1);
  return s + "}";
}

class Runner {
 public:
  explicit Runner(const Scenario& scenario)
      : sc_(scenario), model_(scenario.model), checker_(scenario.model) {}

  RunResult run() {
    RunResult result;
    state_ = initial_state(sc_);
    try {
      for (std::size_t p = 0; p < sc_.phases.size(); ++p) {
        phase_ = static_cast<int>(p);
        if (const auto* roll = std::get_if<RollPhase>(&sc_.phases[p]))
          run_roll(*roll);
        else
          run_gait(std::get<GaitPhase>(sc_.phases[p]));
      }
    } catch (const RunError& e) {
      result.failure = e;
    } catch (const std::exception& e) {
      result.failure = RunError(state_.t, phase_, e.what());
    }
    if (result.failure) {
      traj_.events.push_back({result.failure->t(), result.failure->phase(),
                              std::string("failure: ") + result.failure->what()});
      if (!traj_.phases.empty() && traj_.phases.back().t_end < state_.t)
        traj_.phases.back().t_end = state_.t;
    }
    traj_.max_residual = 0.0;
    traj_.min_clearance = std::numeric_limits<double>::infinity();
    for (const TrajectoryRow& r : traj_.rows) {
      traj_.max_residual = std::max(traj_.max_residual, r.residual);
      traj_.min_clearance = std::min(traj_.min_clearance, r.clearance);
    }
    result.trajectory = std::move(traj_);
    result.final_state = state_;
    return result;
  }

 private:
  // One logged row for the current state.
  void log_row(PhaseKind kind, const std::vector<Contact>& at_start, double clearance) {
    TrajectoryRow row;
    row.t = state_.t;
    row.phase = phase_;
    row.kind = kind;
    row.X_WO = state_.X_WO;
    row.q = state_.q;
    row.contacts = state_.contacts;
    const GraspReport g = grasp_report(model_, state_);
    row.fc = g.fc;
    row.modes = g.modes;
    row.epsilon = g.epsilon;
    row.clearance = clearance;
    for (std::size_t i = 0; i < state_.contacts.size(); ++i)
      if (state_.contacts[i].touching)
        row.residual = std::max(row.residual, contact_residual(model_.fingers[i], state_.q[i],
                                                               *model_.curve, state_.X_WO,
                                                               state_.contacts[i], at_start[i]));
    traj_.rows.push_back(std::move(row));
  }

  double clearance_now() {
    const std::vector<bool> t = touching_mask(state_);
    const ClearanceReport c = checker_.check(state_.X_WO, state_.q, t);
    traj_.clearance_queries += c.queries;
    last_closest_ = c.closest;
    return c.clearance;
  }

  void run_roll(const RollPhase& roll) {
    const double t0 = state_.t, t_end = t0 + roll.duration;
    traj_.phases.push_back({PhaseKind::roll, t0, t_end, -1});
    const std::vector<int> touching = touching_fingers(state_);
    const GraspReport g0 = grasp_report(model_, state_);
    if (!g0.fc)
      throw RunError(t0, phase_,
                     "roll starts without force closure of the fingers in touch " +
                         finger_list(touching));
    const ObjectMotion motion{state_.X_WO, t0, roll.duration, roll.rotation, roll.center,
                              roll.translation};
    const std::vector<Contact> at_start = state_.contacts;
    const std::size_t n = model_.fingers.size();

    // y = [x, y, θ, q (finger-major), (u, ψ) of each finger in touch].
    std::vector<double> y0{state_.X_WO.p.x(), state_.X_WO.p.y(), state_.X_WO.theta};
    for (const auto& q : state_.q) y0.insert(y0.end(), q.begin(), q.end());
    for (const int i : touching) {
      y0.push_back(state_.contacts[static_cast<std::size_t>(i)].u);
      y0.push_back(state_.contacts[static_cast<std::size_t>(i)].psi);
    }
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
        const RollingRates r = rolling_rates(model_.fingers[i], q, curve,
                                             y[contact_offset + 2 * k], X, V, roll.rolling_weight);
        for (int j = 0; j < 3; ++j) ydot[3 + 3 * i + static_cast<std::size_t>(j)] = r.qdot[static_cast<std::size_t>(j)];
        ydot[contact_offset + 2 * k] = r.udot;
        ydot[contact_offset + 2 * k + 1] = r.psidot;
      }
    };

    // Root functions: the FC-surfaces of the contacts in touch, the clearance margin and
    // the joint-limit margins.
    const std::vector<FcSurface> surfaces = fc_surfaces(static_cast<int>(touching.size()));
    struct Limit { std::size_t finger; int joint; bool upper; double value; };
    std::vector<Limit> limits;
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < 3; ++j)
        if (const auto& l = model_.fingers[i].limits[static_cast<std::size_t>(j)]) {
          limits.push_back({i, j, false, l->lower});
          limits.push_back({i, j, true, l->upper});
        }
    const std::size_t clearance_root = surfaces.size();
    const int roots = static_cast<int>(surfaces.size() + 1 + limits.size());
    State scratch = state_;
    OdeRootFn g = [&](double, std::span<const double> y, std::span<double> out) {
      std::vector<double> u(touching.size());
      for (std::size_t k = 0; k < touching.size(); ++k) u[k] = y[contact_offset + 2 * k];
      for (std::size_t s = 0; s < surfaces.size(); ++s)
        out[s] = evaluate(surfaces[s], curve, model_.mu, u);
      unpack(y, scratch);
      const ClearanceReport c = checker_.check(scratch.X_WO, scratch.q, touching_mask(scratch));
      traj_.clearance_queries += c.queries;
      out[clearance_root] = c.clearance - model_.clearance_threshold;
      for (std::size_t l = 0; l < limits.size(); ++l) {
        const double q = y[3 + 3 * limits[l].finger + static_cast<std::size_t>(limits[l].joint)];
        out[clearance_root + 1 + l] = limits[l].upper ? limits[l].value - q : q - limits[l].value;
      }
    };

    OdeOptions options;
    options.method = model_.integrator.method == IntegratorSettings::Method::bdf
                         ? OdeOptions::Method::bdf
                         : OdeOptions::Method::adams;
    options.rtol = model_.integrator.rtol;
    options.atol = model_.integrator.atol;
    options.max_steps = model_.integrator.max_steps;
    options.stop_time = t_end;
    std::optional<OdeIntegrator> ode;
    try {
      ode.emplace(rhs, t0, y0, options);
      ode->set_roots(roots, g);
    } catch (const std::exception& e) {
      throw RunError(t0, phase_, e.what());
    }
    log_row(PhaseKind::roll, at_start, clearance_now());

    std::string cause;
    while (cause.empty()) {
      StepResult r;
      try {
        r = ode->step(t_end);
      } catch (const std::exception& e) {
        throw RunError(state_.t, phase_, std::string("CVODE: ") + e.what());
      }
      state_.t = r.t;
      unpack(ode->y(), state_);
      const double clearance = clearance_now();
      log_row(PhaseKind::roll, at_start, clearance);
      const bool fc = traj_.rows.back().fc;
      if (r.status == StepStatus::root) {
        const std::vector<int> found = ode->roots_found();
        for (std::size_t s = 0; s < surfaces.size() && cause.empty(); ++s)
          if (found[s] != 0 && !fc) cause = "fc_lost";
        if (cause.empty() && found[clearance_root] < 0) cause = "clearance: " + last_closest_;
        for (std::size_t l = 0; l < limits.size() && cause.empty(); ++l)
          if (found[clearance_root + 1 + l] != 0)
            cause = "joint_limit: finger " + std::to_string(limits[l].finger + 1) + " joint " +
                    std::to_string(limits[l].joint + 1);
      }
      if (cause.empty() && !fc) cause = "fc_lost";  // between root functions' sign checks
      if (cause.empty() && r.status == StepStatus::stop_time) cause = "end";
    }
    traj_.events.push_back({state_.t, phase_, cause});
    traj_.phases.back().t_end = state_.t;
    traj_.steps += ode->num_steps();
    traj_.rhs_evals += ode->num_rhs_evals();
  }

  void run_gait(const GaitPhase& gait) {
    const double t0 = state_.t;
    const int f = gait.finger;
    const auto fi = static_cast<std::size_t>(f);
    traj_.phases.push_back({PhaseKind::gait, t0, t0 + gait.duration, f});
    const std::vector<Contact> at_start = state_.contacts;
    // The remaining contacts must hold the object alone.
    if (state_.contacts[fi].touching) {
      State without = state_;
      without.contacts[fi].touching = false;
      if (!grasp_report(model_, without).fc) {
        std::vector<int> rest = touching_fingers(without);
        throw RunError(t0, phase_, "cannot lift finger " + std::to_string(f + 1) +
                                       ": the remaining contacts " + finger_list(rest) +
                                       " are not force-closure");
      }
    }
    const FingerModel& finger = model_.fingers[fi];
    const Pose2 X_WO = state_.X_WO;
    const double r = finger.tip_radius;

    // The path: lift along the contact normal, move in joint space, approach along the
    // new contact's normal (or end at the parking joints).
    std::vector<std::array<double, 3>> path;
    const std::array<double, 3> q_start = state_.q[fi];
    const int elbow_now = q_start[1] >= 0 ? 1 : -1;
    auto straight = [&](const Vec2& from, const Vec2& to, double phi3, int elbow,
                        const char* what) {
      for (int k = 1; k <= gait.samples; ++k) {
        const Vec2 c = from + (to - from) * (static_cast<double>(k) / gait.samples);
        std::optional<std::array<double, 3>> pick;
        for (const auto& q : inverse_kinematics(finger, c, phi3))
          if ((q[1] >= 0 ? 1 : -1) == elbow) pick = q;
        if (!pick)
          throw RunError(t0, phase_, "gait of finger " + std::to_string(f + 1) + ": " + what +
                                         " leaves the finger's workspace");
        path.push_back(*pick);
      }
    };
    std::array<double, 3> q_lifted = q_start;
    const bool was_touching = state_.contacts[fi].touching;
    if (was_touching) {
      const FingerKinematics k = forward_kinematics(finger, q_start);
      const Vec2 n_W = rotate(X_WO.theta, model_.curve->inward_normal(state_.contacts[fi].u));
      straight(k.tip_centre(), k.tip_centre() - gait.lift * n_W, k.phi[2], elbow_now, "the lift");
      q_lifted = path.back();
    }
    const std::size_t lift_end = path.size();
    std::array<double, 3> q_goal;
    std::optional<Contact> landing;
    Vec2 approach_from, approach_to;
    if (gait.target.u) {
      const double u = *gait.target.u;
      const auto placed = place_on_object(model_, f, X_WO, u, gait.target.phi3, gait.target.elbow);
      if (!placed)
        throw RunError(t0, phase_, "gait of finger " + std::to_string(f + 1) + ": u = " +
                                       format_double(u) + " is out of reach");
      landing = placed->second;
      const Vec2 n_W = rotate(X_WO.theta, model_.curve->inward_normal(u));
      approach_to = transform(X_WO, model_.curve->point(u)) - r * n_W;
      approach_from = approach_to - gait.lift * n_W;
      const auto above = inverse_kinematics(finger, approach_from, gait.target.phi3);
      bool found = false;
      for (const auto& q : above)
        if ((q[1] >= 0 ? 1 : -1) == gait.target.elbow) {
          q_goal = q;
          found = true;
        }
      if (!found)
        throw RunError(t0, phase_, "gait of finger " + std::to_string(f + 1) +
                                       ": the approach point is out of reach");
    } else {
      q_goal = *gait.target.joints;
    }
    // Joint-space transfer, each joint the short way round.
    for (int k = 1; k <= gait.samples; ++k) {
      const double s = static_cast<double>(k) / gait.samples;
      std::array<double, 3> q;
      for (int j = 0; j < 3; ++j)
        q[j] = q_lifted[j] + s * std::remainder(q_goal[j] - q_lifted[j], kTwoPi);
      path.push_back(q);
    }
    const std::size_t transfer_end = path.size();
    if (landing) straight(approach_from, approach_to, gait.target.phi3, gait.target.elbow, "the approach");

    // Check and log every sample: the finger is in the air until the last one. Along the
    // lift and the approach, which run along the contact normal, the tip itself is not
    // checked against the object.
    state_.contacts[fi].touching = false;
    traj_.events.push_back({t0, phase_, "lift finger " + std::to_string(f + 1)});
    for (std::size_t k = 0; k < path.size(); ++k) {
      state_.t = t0 + gait.duration * static_cast<double>(k + 1) / static_cast<double>(path.size());
      state_.q[fi] = path[k];
      const bool last = k + 1 == path.size();
      if (last && landing) state_.contacts[fi] = *landing;
      std::vector<bool> t = touching_mask(state_);
      t[fi] = k < lift_end || k >= transfer_end;
      const ClearanceReport c = checker_.check(state_.X_WO, state_.q, t);
      traj_.clearance_queries += c.queries;
      if (!(c.clearance > 0.0))
        throw RunError(state_.t, phase_, "gait of finger " + std::to_string(f + 1) +
                                             ": the path interferes (" + c.closest + ")");
      std::vector<Contact> start_now = at_start;
      if (last && landing) start_now[fi] = *landing;
      log_row(PhaseKind::gait, start_now, c.clearance);
    }
    traj_.events.push_back({state_.t, phase_,
                            landing ? "place finger " + std::to_string(f + 1)
                                    : "park finger " + std::to_string(f + 1)});
    traj_.phases.back().t_end = state_.t;
  }

  const Scenario& sc_;
  const Model& model_;
  InterferenceChecker checker_;
  State state_;
  int phase_ = 0;
  Trajectory traj_;
  std::string last_closest_;
};

}  // namespace

RunError::RunError(double t, int phase, const std::string& cause)
    : std::runtime_error(cause), t_(t), phase_(phase) {}

State initial_state(const Scenario& sc) {
  State s;
  s.t = 0.0;
  s.X_WO = sc.initial_pose;
  const std::size_t n = sc.model.fingers.size();
  s.q.resize(n);
  s.contacts.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const FingerPlacement& p = sc.initial[i];
    if (p.u) {
      const auto placed = place_on_object(sc.model, static_cast<int>(i), s.X_WO, *p.u, p.phi3, p.elbow);
      if (!placed)
        throw InputError(sc.source + ": initial.fingers[" + std::to_string(i + 1) +
                         "]: the contact at u = " + format_double(*p.u) +
                         " is out of the finger's reach");
      s.q[i] = placed->first;
      s.contacts[i] = placed->second;
    } else {
      s.q[i] = *p.joints;
    }
  }
  return s;
}

RunResult run_scenario(const Scenario& scenario) { return Runner(scenario).run(); }

}  // namespace fingergait::sim
