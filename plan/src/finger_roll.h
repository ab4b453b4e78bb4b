// One finger rolling alone on the object while the object turns about its own origin: the
// planner's cheap look-ahead (planner.h, step 3). Private to plan.
//
// The fingers of a roll roll independently — each has its own free rate, resolved by least
// joint speed (sim/rolling.h: rolling_rates) — so how far a grasp can roll is bounded by the
// least of its fingers' own reaches. With the object turning about p_WO at unit rate
// (V_WO = (±1, 0): the rotation angle α is the independent variable), the finger's joints
// and contact parameter follow
//   d(q, u)/dα = rolling_rates(finger, q, curve, u, X_WO(α), V_WO, 0),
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

// Finger f of state s rolls from posture q0 at contact u0 while the object turns by up to
// `rotation` (signed: the direction of the turn) about p_WO.
FingerRollPath roll_alone(const sim::Model& model, const sim::InterferenceChecker& checker,
                          const sim::State& s, int f, const std::array<double, 3>& q0, double u0,
                          double rotation, double step, double reach_max, double threshold);

}  // namespace fingergait::plan
