#include "fingergait/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <variant>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/placement.h"
#include "phases/phases.h"

namespace fingergait::sim {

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
    case FailureKind::load_limit:
      return "load_limit";
    case FailureKind::interrupted:
      return "interrupted";
  }
  return "?";
}

RunError::RunError(double t, int phase, FailureKind kind, const std::string& cause)
    : std::runtime_error(cause), t_(t), phase_(phase), kind_(kind) {}

namespace {

// initial_state's two forms: `checker` null makes one if a finger's posture is to be chosen.
State initial_state_with(const Scenario& sc, const InterferenceChecker* checker) {
  State s;
  s.t = 0.0;
  s.X_WO = sc.initial_pose;
  const std::size_t n = sc.model.fingers.size();
  FINGERGAIT_DEMAND(sc.initial.size() == n);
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
  std::optional<InterferenceChecker> own;
  for (std::size_t i = 0; i < n; ++i) {
    const FingerPlacement& p = sc.initial[i];
    if (!p.u || !p.choose_phi3) continue;
    if (checker == nullptr) checker = &own.emplace(sc.model);
    const std::vector<bool> touching = touching_mask(s);
    const auto choice = choose_posture(sc.model, *checker, s.X_WO, s.q, touching,
                                       static_cast<int>(i), *p.u, p, Approach{});
    if (!choice) throw unreachable(i);
    s.q[i] = choice->posture.q;
    s.contacts[i] = choice->posture.contact;
  }
  return s;
}

}  // namespace

State initial_state(const Scenario& sc) { return initial_state_with(sc, nullptr); }

State initial_state(const Scenario& sc, const InterferenceChecker& checker) {
  return initial_state_with(sc, &checker);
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
  const std::size_t first_phase = trajectory.phases.size();
  internal::PhaseContext ctx(model_, checker_, control, state, trajectory, index);
  try {
    ctx.check_stop();
    // The one dispatch on the kind of phase: each kind has its runner (src/phases/phases.h).
    std::visit(
        [&](const auto& p) {
          using P = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<P, RollPhase>) {
            internal::run_roll(ctx, p);
          } else if constexpr (std::is_same_v<P, SlidePhase>) {
            internal::run_slide(ctx, p);
          } else {
            static_assert(std::is_same_v<P, GaitPhase>);
            internal::run_gait(ctx, p);
          }
        },
        phase);
  } catch (const RunError& e) {
    failure = e;
  }
  if (!failure) {
    // Each kind's runner records exactly one phase, ended no earlier than it started.
    FINGERGAIT_DEMAND(trajectory.phases.size() == first_phase + 1 &&
                      trajectory.phases.back().t_end >= trajectory.phases.back().t_start);
    FINGERGAIT_DEMAND(state.q.size() == model_.fingers.size() &&
                      state.contacts.size() == model_.fingers.size());
    return failure;
  }
  Event failed;
  failed.t = failure->t();
  failed.phase = failure->phase();
  failed.kind = EventKind::failure;
  failed.cause = failure->what();
  trajectory.events.push_back(std::move(failed));
  // The failed phase ends where the run stopped; a roll's or a slide's achieved motion is
  // what its rows show (the rolling motion keeps it as its rows go).
  if (trajectory.phases.size() > first_phase) {
    PhaseRecord& rec = trajectory.phases.back();
    rec.t_end = failure->t();
    rec.failed = failure->kind();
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
