// One finger rolling alone on the object while the object turns about its own origin: the
// planner's cheap look-ahead (planner.h, step 3). Private to plan.
//
// The fingers of a roll roll independently — each has its own free rate, resolved by least
// joint speed plus rolling_weight times the rolling speed (sim/rolling.h: rolling_rates) — so
// how far a grasp can roll is bounded by the least of its fingers' own reaches. With the
// object turning about p_WO at unit rate (V_WO = (±1, 0): the rotation angle α is the
// independent variable), the finger's joints and contact parameter follow
//   d(q, u)/dα = rolling_rates(finger, q, curve, u, X_WO(α), V_WO, rolling_weight),
// integrated here by classical RK4 in steps of `step` rad up to min(|rotation|, reach_max),
// the last step shortened to end there exactly. The roll ends
// at the last step before the finger's clearance (InterferenceChecker::check_finger: its
// links against the object, its bodies against the other fingers as they stand) falls to
// `threshold`, a joint leaves its limits, or the rates meet a singularity
// (RollingSingularity).
#pragma once

#include <array>
#include <vector>

#include "fingergait/sim/interference.h"
#include "fingergait/sim/model.h"

namespace fingergait::plan {

struct FingerRollPath {
  double reach = 0.0;         // rad of rotation reached, ≥ 0: alpha.back(), or 0
  std::vector<double> alpha;  // the rotation (rad, ≥ 0) after each step
  std::vector<double> u;      // the contact parameter after each step
};

// How a look-ahead roll goes: the object turns by up to `rotation` (rad, signed: the
// direction of the turn), at most reach_max, in RK4 steps of `step`; it ends where the
// clearance falls to `threshold`; the redundancy is resolved with `rolling_weight` (as the
// roll phase's key of that name).
struct RollAlone {
  double rotation = 0.0;
  double step = 0.0;
  double reach_max = 0.0;
  double threshold = 0.0;
  double rolling_weight = 0.0;
};

// Finger f of state s rolls from posture q0 at contact u0 while the object turns about p_WO.
FingerRollPath roll_alone(const sim::Model& model, const sim::InterferenceChecker& checker,
                          const sim::State& s, int f, const std::array<double, 3>& q0, double u0,
                          const RollAlone& how);

}  // namespace fingergait::plan
