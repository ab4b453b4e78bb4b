// Private to plan. The path along which the search (search.h) moves the object: the straight
// line in (x, y, θ) from the start pose to the goal's, measured by a progress σ,
//   θ(σ) = θ_0 + σ ω̂,   p(σ) = p_0 + σ v̂,   0 ≤ σ/σ_goal ≤ 1,
//   σ_goal = s · max(|Δθ|, |Δp| / ℓ),   ω̂ = Δθ / σ_goal,   v̂ = Δp / σ_goal,
// with (Δθ, Δp) the goal's rotation and translation, s the sign of Δθ (+1 for a pure
// translation) and ℓ = max(1, the object's largest radius). Where the rotation dominates,
// ω̂ = 1 and σ is the rotation itself, so a turn is searched exactly as a rotation (a goal
// translation then goes along with it); where the translation dominates, σ counts the
// distance moved in units of ℓ: radians of the turn that would move the object's farthest
// point as far. Every roll of a plan moves the object along the line, its rotation and
// translation in the goal's proportion (a roll's rotation and translation follow one motion
// profile, so a roll stopped at an event has done the same fraction of both).
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "fingergait/core/types.h"
#include "fingergait/plan/task.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::plan::internal {

struct GoalPath {
  double goal = 0.0;           // σ_goal (signed)
  double omega = 1.0;          // ω̂ = dθ/dσ
  Vec2 v = Vec2::Zero();       // v̂ = dp/dσ
  bool rotation_leads = true;  // |Δθ| ≥ |Δp| / ℓ: σ is the rotation
  Vec2 per_rad = Vec2::Zero();  // Δp / Δθ where Δθ ≠ 0: the translation a roll pairs with its turn
  double angle_tolerance = 0.0;     // rad: the goal's rotation reached within it
  double position_tolerance = 0.0;  // the goal's translation reached within it

  // σ of a displacement (Δθ, Δp) along the line: the rotation where it leads, else the
  // displacement's projection on v̂.
  double progress_of(double rotation, const Vec2& translation) const {
    return rotation_leads ? rotation / omega : translation.dot(v) / v.squaredNorm();
  }
  // The rotation and translation of a roll of progress `sigma` along the line. `angle`
  // takes a rotation to the angle the scenario file writes exactly (search.h: file_angle),
  // so that the roll replays from plan.yaml as simulated; the translation follows the
  // written rotation where the goal turns at all.
  template <class FileAngle>
  std::pair<double, Vec2> roll(double sigma, FileAngle angle) const {
    if (omega == 0.0) return {0.0, sigma * v};
    const double rotation = angle(sigma * omega);
    return {rotation, per_rad * rotation};
  }
  // Whether progress `sigma` is at the goal: the rotation and the translation left each
  // within its tolerance.
  bool at_goal(double sigma) const {
    const double left = std::abs(goal - sigma);
    return left * std::abs(omega) <= angle_tolerance && left * v.norm() <= position_tolerance;
  }
};

// ℓ of the line above for the task's object.
inline double path_length_scale(const Task& task) {
  return std::max(1.0, task.scenario.model.curve->max_radius());
}

// The goal's path and tolerances: goal.tolerance for the angle, and for the position
// goal.position_tolerance where given, else goal.tolerance · ℓ (the distance that angle moves
// the object's farthest point).
inline GoalPath goal_path(const Task& task) {
  const Goal& g = task.goal;
  const double l = path_length_scale(task);
  GoalPath path;
  path.rotation_leads = std::abs(g.rotation) >= g.translation.norm() / l;
  const double sign = g.rotation < 0.0 ? -1.0 : 1.0;
  path.goal = path.rotation_leads ? g.rotation : sign * g.translation.norm() / l;
  if (path.goal != 0.0) {
    path.omega = path.rotation_leads ? 1.0 : g.rotation / path.goal;
    path.v = g.translation / path.goal;
  }
  if (g.rotation != 0.0) path.per_rad = g.translation / g.rotation;
  path.angle_tolerance = g.tolerance;
  path.position_tolerance = g.position_tolerance.value_or(g.tolerance * l);
  return path;
}

}  // namespace fingergait::plan::internal
