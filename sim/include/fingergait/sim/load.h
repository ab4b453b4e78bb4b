// Loads, contact forces and joint torques (section 2 of the issue "plans a hand can carry
// out"): what the touching fingers must push with to hold the object against each external
// wrench of Model::loads, and what that asks of their joints.
//
// A load entry is a wrench in W at the object's origin (model.h: Load). In the object frame
// O it is w_ext = [R(θ)ᵀ f_W; τ] (a torque is the same in every frame). The contact forces
// of the holders, each inside its friction cone (at Model::load_mu, by default mu), that
// balance it with the largest normal force least are grip_force's LP (core/grip_force.h):
//   z* = min z   subject to   W x = −w_ext,   x ≥ 0,   a_i + b_i ≤ z,
// and finger i's force on the object is f_i = a_i f_i^+ + b_i f_i^- (in O; R(θ) f_i in W).
// Its tip pushes with f_i at the contact point p_i, so its joints must give
//   τ_i = J_i(q)ᵀ [f_i; (p_i − c_i) × f_i]                                       (τ = Jᵀ F)
// with J_i the Jacobian of the tip centre c_i and of φ_3 (hand.h): joint j turns the force's
// point about itself, τ_ij = (p_i − o_ij) × f_i, o_ij the joint's position.
// A row's grip_force is the largest z* over the entries, its torque of finger i the largest
// |τ_ij| over the joints and the entries (0 for a finger not holding). The row is within the
// hand's limits when every entry is balanced (z* finite) and every holder's normal force and
// joint torques in the entries' solutions are within its max_normal_force and
// max_joint_torque (model.h) — the forces of least largest normal force, so a row refused
// here might still be held by other forces of a larger normal force on another finger.
// In a slide row the holders carry the load; the slider's own push is holding_force's.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fingergait/sim/model.h"

namespace fingergait::sim {

struct LoadReport {
  double grip_force = 0.0;     // the largest z* over the entries; +∞ when one is not held
  std::vector<double> torque;  // per finger, the largest |τ_ij|; 0 when not holding
  // The entry held with the largest z* (0-based) and its contact forces on the object in W,
  // one per holder in the holders' order; empty when no entry is held.
  std::size_t worst = 0;
  std::vector<Vec2> worst_forces_W;
  // Why the row is past a limit: "finger 2 normal force 12.3 above max_normal_force 10",
  // "finger 1 joint torque …", "load 1 cannot be held by fingers {1,2}"; none: within.
  std::optional<std::string> past_limit;
};

// The force of a load entry in W: m g for a gravity entry, else its force.
Vec2 load_force_W(const Load& load);

// The loads of `model` on the holders (0-based finger indices, each touching in s), the
// object at s.X_WO; requires model.loads not empty.
LoadReport load_report(const Model& model, const State& s, const std::vector<int>& holders);

}  // namespace fingergait::sim
