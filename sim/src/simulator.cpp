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

// The placement of finger i on p_O(u) that the scenario asks for, or, where it leaves
// link 3's angle (and the elbow) to the engine, the reachable one with the largest
// clearance of finger i to the object and the other fingers (at their joints in `s`):
// link 3 within ±60° of the inward normal in 5° steps, both elbows unless one is given.
std::optional<std::pair<std::array<double, 3>, Contact>> choose_placement(
    const Model& model, const InterferenceChecker& checker, const State& s, int i, double u,
    const FingerPlacement& p) {
  if (!p.choose_phi3) return place_on_object(model, i, s.X_WO, u, p.phi3, p.elbow);
  const Vec2 n_W = rotate(s.X_WO.theta, model.curve->inward_normal(u));
  const double normal = std::atan2(n_W.y(), n_W.x());
  std::optional<std::pair<std::array<double, 3>, Contact>> best;
  double best_clearance = -1.0;
  for (const int elbow : {1, -1}) {
    if (!p.choose_elbow && elbow != p.elbow) continue;
    for (const double phi3 : placement_phi3_candidates(p, normal)) {
      const auto placed = place_on_object(model, i, s.X_WO, u, phi3, elbow);
      if (!placed) continue;
      std::vector<std::array<double, 3>> q = s.q;
      std::vector<bool> touching;
      for (const Contact& c : s.contacts) touching.push_back(c.touching);
      q[static_cast<std::size_t>(i)] = placed->first;
      touching[static_cast<std::size_t>(i)] = true;
      const double c = checker.check_finger(i, s.X_WO, q, touching).clearance;
      if (c > best_clearance) {
        best_clearance = c;
        best = placed;
      }
    }
  }
  return best;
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
  Runner(const Scenario& scenario, const RunControl& control)
      : sc_(scenario), model_(scenario.model), checker_(scenario.model), control_(control) {}

  RunResult run() {
    RunResult result;
    state_ = initial_state(sc_);
    try {
      for (std::size_t p = 0; p < sc_.phases.size(); ++p) {
        phase_ = static_cast<int>(p);
        check_stop();
        if (const auto* roll = std::get_if<RollPhase>(&sc_.phases[p]))
          run_roll(*roll);
        else
          run_gait(std::get<GaitPhase>(sc_.phases[p]));
      }
    } catch (const RunError& e) {
      result.failure = e;
    } catch (const std::exception& e) {
      result.failure = RunError(state_.t, phase_, FailureKind::solver, e.what());
    }
    if (result.failure) {
      traj_.events.push_back({result.failure->t(), result.failure->phase(),
                              std::string("failure: ") + result.failure->what()});
      // The failed phase ends where the run stopped.
      if (!traj_.phases.empty()) traj_.phases.back().t_end = result.failure->t();
    }
    traj_.max_residual = 0.0;
    traj_.min_clearance = std::numeric_limits<double>::infinity();
    for (const TrajectoryRow& r : traj_.rows) {
      traj_.max_residual = std::max(traj_.max_residual, r.residual);
      traj_.min_clearance = std::min(traj_.min_clearance, r.clearance);
    }
    traj_.curve_deviation = checker_.curve_deviation();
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
      throw RunError(t0, phase_, FailureKind::force_closure,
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
        RollingRates r;
        try {
          r = rolling_rates(model_.fingers[i], q, curve, y[contact_offset + 2 * k], X, V,
                            roll.rolling_weight);
        } catch (const RollingSingularity& e) {
          throw RunError(t, phase_,
                         e.kind() == RollingSingularity::Kind::contact
                             ? FailureKind::singular_contact
                             : FailureKind::kinematic_singularity,
                         "finger " + std::to_string(i + 1) + ": " + e.what());
        }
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
    options.stop_time = t_end;
    options.min_step = model_.integrator.min_step;
    options.max_step = model_.integrator.max_step;
    options.max_error_test_failures = model_.integrator.max_error_test_failures;
    options.max_convergence_failures = model_.integrator.max_convergence_failures;
    options.max_nonlinear_iterations = model_.integrator.max_nonlinear_iterations;
    std::optional<OdeIntegrator> ode;
    try {
      ode.emplace(rhs, t0, y0, options);
      ode->set_roots(roots, g);
    } catch (const std::exception& e) {
      throw RunError(t0, phase_, FailureKind::solver, std::string("CVODE: ") + e.what());
    }
    const double clearance0 = clearance_now();
    if (clearance0 <= model_.clearance_threshold)
      throw RunError(t0, phase_, FailureKind::interference,
                     "roll starts with clearance " + format_double(clearance0) +
                         " at or below the threshold (" + last_closest_ + ")");
    log_row(PhaseKind::roll, at_start, clearance0);

    std::string cause;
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
                           std::to_string(model_.integrator.max_steps) +
                           " steps taken in this roll before t = " + format_double(t_end));
      }
      StepResult r;
      try {
        r = ode->step(t_end);
      } catch (const RunError& e) {
        // From the right-hand side at a trial time: the run ends at the last accepted step.
        account();
        throw RunError(state_.t, phase_, e.kind(),
                       std::string(e.what()) + " (rates at t = " + format_double(e.t()) + ")");
      } catch (const std::exception& e) {
        account();
        throw RunError(state_.t, phase_, FailureKind::solver, std::string("CVODE: ") + e.what());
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
    account();
  }

  // The IK solution with the requested elbow sign, if reachable.
  static std::optional<std::array<double, 3>> ik_elbow(const FingerModel& finger, const Vec2& c,
                                                       double phi3, int elbow) {
    for (const auto& q : inverse_kinematics(finger, c, phi3))
      if ((q[1] >= 0 ? 1 : -1) == elbow) return q;
    return std::nullopt;
  }

  // Joint-space samples from a to b (exclusive of a), each joint the short way round.
  static void joint_segment(const std::array<double, 3>& a, const std::array<double, 3>& b,
                            int samples, std::vector<std::array<double, 3>>& path) {
    for (int k = 1; k <= samples; ++k) {
      const double s = static_cast<double>(k) / samples;
      std::array<double, 3> q;
      for (int j = 0; j < 3; ++j) q[j] = a[j] + s * std::remainder(b[j] - a[j], kTwoPi);
      path.push_back(q);
    }
  }

  // Samples of the tip centre along a straight line with link 3 at a fixed angle; false
  // when a sample is out of reach.
  static bool straight_segment(const FingerModel& finger, const Vec2& from, const Vec2& to,
                               double phi3, int elbow, int samples,
                               std::vector<std::array<double, 3>>& path) {
    for (int k = 1; k <= samples; ++k) {
      const Vec2 c = from + (to - from) * (static_cast<double>(k) / samples);
      const auto q = ik_elbow(finger, c, phi3, elbow);
      if (!q) return false;
      path.push_back(*q);
    }
    return true;
  }

  // The transfer through free space from q_a (tip centre c_a) to q_b (tip centre c_b).
  // Candidates, tried in order until one is interference-free: a straight line in joint
  // space; then out along the ray from the object's centre, round a circle about it and
  // in again, for circles of growing radius, with link 3's angle turning evenly.
  std::vector<std::vector<std::array<double, 3>>> transfer_candidates(
      const FingerModel& finger, const std::array<double, 3>& q_a,
      const std::array<double, 3>& q_b, int samples) const {
    std::vector<std::vector<std::array<double, 3>>> out;
    out.emplace_back();
    joint_segment(q_a, q_b, samples, out.back());
    const FingerKinematics ka = forward_kinematics(finger, q_a), kb = forward_kinematics(finger, q_b);
    const Vec2 o = state_.X_WO.p;
    const Vec2 da = ka.tip_centre() - o, db = kb.tip_centre() - o;
    const double a0 = std::atan2(da.y(), da.x());
    const double sweep = std::remainder(std::atan2(db.y(), db.x()) - a0, kTwoPi);
    const double phi_a = ka.phi[2];
    const double dphi = std::remainder(kb.phi[2] - phi_a, kTwoPi);
    const int elbow_a = q_a[1] >= 0 ? 1 : -1, elbow_b = q_b[1] >= 0 ? 1 : -1;
    const double rho = model_.curve->max_radius() + finger.tip_radius;
    for (const double margin : {0.3, 0.8, 1.5}) {
      const double radius = std::max({rho + margin, da.norm(), db.norm()});
      std::vector<std::array<double, 3>> path;
      const int n = 3 * samples;
      bool ok = true;
      std::array<double, 3> prev = q_a;
      for (int k = 0; k <= n && ok; ++k) {
        // Out (first third), round (second), in (last) with link 3 turning evenly.
        const double s = static_cast<double>(k) / n;
        Vec2 c;
        if (k <= samples) {
          const double w = static_cast<double>(k) / samples;
          c = o + da.normalized() * (da.norm() + w * (radius - da.norm()));
        } else if (k <= 2 * samples) {
          const double w = static_cast<double>(k - samples) / samples;
          c = o + radius * Vec2(std::cos(a0 + w * sweep), std::sin(a0 + w * sweep));
        } else {
          const double w = static_cast<double>(k - 2 * samples) / samples;
          c = o + db.normalized() * (radius + w * (db.norm() - radius));
        }
        const int elbow = k <= 2 * samples ? elbow_a : elbow_b;
        const auto q = ik_elbow(finger, c, phi_a + s * dphi, elbow);
        if (!q) {
          ok = false;
          break;
        }
        if (k == 2 * samples + 1 && elbow_a != elbow_b) joint_segment(prev, *q, samples, path);
        if (k > 0) path.push_back(*q);
        prev = *q;
      }
      if (ok) {
        path.back() = q_b;
        out.push_back(std::move(path));
      }
    }
    return out;
  }

  void run_gait(const GaitPhase& gait) {
    const double t0 = state_.t;
    const int f = gait.finger;
    const auto fi = static_cast<std::size_t>(f);
    const std::string who = "gait of finger " + std::to_string(f + 1);
    traj_.phases.push_back({PhaseKind::gait, t0, t0 + gait.duration, f});
    const std::vector<Contact> at_start = state_.contacts;
    // The remaining contacts must hold the object alone.
    if (state_.contacts[fi].touching) {
      State without = state_;
      without.contacts[fi].touching = false;
      if (!grasp_report(model_, without).fc)
        throw RunError(t0, phase_, FailureKind::force_closure,
                       "cannot lift finger " + std::to_string(f + 1) + ": the remaining contacts " +
                           finger_list(touching_fingers(without)) + " are not force-closure");
    }
    const FingerModel& finger = model_.fingers[fi];
    const Pose2 X_WO = state_.X_WO;
    const double r = finger.tip_radius;
    const std::array<double, 3> q_start = state_.q[fi];

    // Lift: back off along the contact normal with link 3 fixed.
    std::vector<std::array<double, 3>> lift;
    std::array<double, 3> q_lifted = q_start;
    if (state_.contacts[fi].touching) {
      const FingerKinematics k = forward_kinematics(finger, q_start);
      const Vec2 n_W = rotate(X_WO.theta, model_.curve->inward_normal(state_.contacts[fi].u));
      if (!straight_segment(finger, k.tip_centre(), k.tip_centre() - gait.lift * n_W, k.phi[2],
                            q_start[1] >= 0 ? 1 : -1, gait.samples, lift))
        throw RunError(t0, phase_, FailureKind::unreachable,
                       who + ": the lift leaves the finger's workspace");
      q_lifted = lift.back();
    }
    // Approach: from above the new contact along its normal, or straight to the parking
    // joints.
    std::vector<std::array<double, 3>> approach;
    std::array<double, 3> q_goal;
    std::optional<Contact> landing;
    if (gait.target.u) {
      const double u = *gait.target.u;
      State others = state_;
      others.contacts[fi].touching = false;
      const auto placed = choose_placement(model_, checker_, others, f, u, gait.target);
      if (!placed)
        throw RunError(t0, phase_, FailureKind::unreachable,
                       who + ": u = " + format_double(u) + " is out of reach");
      landing = placed->second;
      const double phi3 = forward_kinematics(finger, placed->first).phi[2];
      const int elbow = placed->first[1] >= 0 ? 1 : -1;
      const Vec2 n_W = rotate(X_WO.theta, model_.curve->inward_normal(u));
      const Vec2 to = transform(X_WO, model_.curve->point(u)) - r * n_W;
      const Vec2 from = to - gait.lift * n_W;
      const auto above = ik_elbow(finger, from, phi3, elbow);
      if (!above)
        throw RunError(t0, phase_, FailureKind::unreachable,
                       who + ": the approach point is out of reach");
      q_goal = *above;
      if (!straight_segment(finger, from, to, phi3, elbow, gait.samples, approach))
        throw RunError(t0, phase_, FailureKind::unreachable,
                       who + ": the approach leaves the finger's workspace");
    } else {
      q_goal = *gait.target.joints;
    }

    // Check every sample of lift, transfer candidate and approach; the finger is in the
    // air until the last sample. Along the lift and the approach, which run along the
    // contact normal, the tip itself is not checked against the object.
    state_.contacts[fi].touching = false;
    std::vector<bool> touching = touching_mask(state_);
    auto clearance_at = [&](const std::array<double, 3>& q, bool near_object) {
      std::vector<std::array<double, 3>> qs = state_.q;
      qs[fi] = q;
      touching[fi] = near_object;
      const ClearanceReport c = checker_.check(X_WO, qs, touching);
      traj_.clearance_queries += c.queries;
      return c;
    };
    struct Sample {
      std::array<double, 3> q;
      double clearance;
    };
    std::vector<Sample> samples;
    for (const auto& q : lift) {
      const ClearanceReport c = clearance_at(q, true);
      if (!(c.clearance > 0.0))
        throw RunError(t0, phase_, FailureKind::interference,
                       who + ": the lift interferes (" + c.closest + ")");
      samples.push_back({q, c.clearance});
    }
    std::string blocked;
    bool transferred = false;
    for (const auto& candidate : transfer_candidates(finger, q_lifted, q_goal, gait.samples)) {
      std::vector<Sample> trial;
      for (const auto& q : candidate) {
        const ClearanceReport c = clearance_at(q, false);
        if (!(c.clearance > 0.0)) {
          blocked = c.closest;
          break;
        }
        trial.push_back({q, c.clearance});
      }
      if (trial.size() == candidate.size()) {
        samples.insert(samples.end(), trial.begin(), trial.end());
        transferred = true;
        break;
      }
    }
    if (!transferred)
      throw RunError(t0, phase_, FailureKind::interference,
                     who + ": no interference-free path found (" + blocked + ")");
    for (const auto& q : approach) {
      const ClearanceReport c = clearance_at(q, true);
      if (!(c.clearance > 0.0))
        throw RunError(t0, phase_, FailureKind::interference,
                       who + ": the approach interferes (" + c.closest + ")");
      samples.push_back({q, c.clearance});
    }

    traj_.events.push_back(
        {t0, phase_, (at_start[fi].touching ? "lift finger " : "move finger ") + std::to_string(f + 1)});
    for (std::size_t k = 0; k < samples.size(); ++k) {
      check_stop();
      state_.t = t0 + gait.duration * static_cast<double>(k + 1) / static_cast<double>(samples.size());
      state_.q[fi] = samples[k].q;
      const bool last = k + 1 == samples.size();
      std::vector<Contact> start_now = at_start;
      if (last && landing) {
        state_.contacts[fi] = *landing;
        start_now[fi] = *landing;
      }
      log_row(PhaseKind::gait, start_now, samples[k].clearance);
    }
    traj_.events.push_back({state_.t, phase_,
                            (landing ? "place finger " : "park finger ") + std::to_string(f + 1)});
    traj_.phases.back().t_end = state_.t;
  }

  // Ends the run at this point when the caller asked it to stop.
  void check_stop() const {
    if (!control_.stop) return;
    if (std::optional<std::string> cause = control_.stop())
      throw RunError(state_.t, phase_, FailureKind::interrupted, *cause);
  }

  const Scenario& sc_;
  const Model& model_;
  InterferenceChecker checker_;
  RunControl control_;
  State state_;
  int phase_ = 0;
  Trajectory traj_;
  std::string last_closest_;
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
  // Fingers with a given posture (and a first guess for the others), then the postures
  // the engine chooses, each against the fingers placed so far.
  for (std::size_t i = 0; i < n; ++i) {
    const FingerPlacement& p = sc.initial[i];
    if (!p.u) {
      s.q[i] = *p.joints;
      continue;
    }
    const Vec2 n_W = rotate(s.X_WO.theta, sc.model.curve->inward_normal(*p.u));
    const double phi3 = p.choose_phi3 ? std::atan2(n_W.y(), n_W.x()) : p.phi3;
    std::optional<std::pair<std::array<double, 3>, Contact>> placed;
    for (const int elbow : {p.elbow, -p.elbow}) {
      if (!placed && (elbow == p.elbow || p.choose_elbow))
        placed = place_on_object(sc.model, static_cast<int>(i), s.X_WO, *p.u, phi3, elbow);
    }
    if (!placed && !p.choose_phi3) throw unreachable(i);
    if (placed) {
      s.q[i] = placed->first;
      s.contacts[i] = placed->second;
    }
  }
  const InterferenceChecker checker(sc.model);
  for (std::size_t i = 0; i < n; ++i) {
    const FingerPlacement& p = sc.initial[i];
    if (!p.u || !p.choose_phi3) continue;
    const auto placed = choose_placement(sc.model, checker, s, static_cast<int>(i), *p.u, p);
    if (!placed) throw unreachable(i);
    s.q[i] = placed->first;
    s.contacts[i] = placed->second;
  }
  return s;
}

RunResult run_scenario(const Scenario& scenario, const RunControl& control) {
  return Runner(scenario, control).run();
}

}  // namespace fingergait::sim
