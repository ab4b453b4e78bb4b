// One finger rolling alone on the object while the object moves along a line in (x, y, θ):
// the planner's cheap look-ahead (planner.h, step 3). Private to plan.
//
// The fingers of a roll roll independently — each has its own free rate, resolved by least
// joint speed plus rolling_weight times the rolling speed (sim/rolling.h: rolling_rates) — so
// how far a grasp can roll is bounded by the least of its fingers' own reaches. With the
// object moving at a constant twist V_WO per unit of the independent variable α ≥ 0,
//   X_WO(α) = (p_WO + α v, θ_WO + α ω),
// (V_WO = (±1, 0): α is the rotation angle of a turn about the object's origin; the planner's
// α is the progress along its goal's path, plan/src/goal_path.h), the finger's joints and
// contact parameter follow
//   d(q, u)/dα = rolling_rates(finger, q, curve, u, X_WO(α), V_WO, rolling_weight),
// integrated here by classical RK4 in steps of `step` up to min(extent, reach_max),
// the last step shortened to end there exactly. The roll ends
// at the last step before the finger's clearance (InterferenceChecker::check_finger: its
// links against the object, its bodies against the other fingers as they stand) falls to
// `threshold`, a joint leaves its limits, the elbow crosses straight (sin q_2 changes sign
// in a step), or the rates meet a singularity (RollingSingularity). With
// first_step_halvings > 0, a finger stopped within its first step is measured by that step
// halved, as often at most, so that a grasp blocked early still counts for the little it
// rolls (the planner asks for it where the translation leads: every point of the object then
// moves by the whole step, where a turn moves its contacts less than its farthest point).
#pragma once

#include <array>
#include <vector>

#include "fingergait/sim/interference.h"
#include "fingergait/sim/model.h"

namespace fingergait::plan {

struct FingerRollPath {
  double reach = 0.0;         // α reached, ≥ 0: alpha.back(), or 0
  std::vector<double> alpha;  // α (≥ 0) after each step
  std::vector<double> u;      // the contact parameter after each step
};

// How a look-ahead roll goes: α runs up to `extent` (≥ 0), at most reach_max, in RK4 steps of
// `step`, the object moving at `velocity` per unit α; it ends where the clearance falls to
// `threshold`; the redundancy is resolved with `rolling_weight` (as the roll phase's key of
// that name).
struct RollAlone {
  double extent = 0.0;
  Twist2 velocity{1.0, Vec2::Zero()};
  double step = 0.0;
  double reach_max = 0.0;
  double threshold = 0.0;
  double rolling_weight = 0.0;
  int first_step_halvings = 0;
};

// Finger f of state s rolls from posture q0 at contact u0 while the object moves.
FingerRollPath roll_alone(const sim::Model& model, const sim::InterferenceChecker& checker,
                          const sim::State& s, int f, const std::array<double, 3>& q0, double u0,
                          const RollAlone& how);

}  // namespace fingergait::plan
