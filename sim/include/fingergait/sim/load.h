// Loads, contact forces and joint torques (section 2 of the issue "plans a hand can carry
// out"): what the touching fingers must push with to hold the object against each external
// wrench of Model::loads, what that asks of their joints, and whether the hand's limits allow
// it.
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
// |τ_ij| over the joints and the entries (0 for a finger not holding): the forces of least
// largest normal force, whatever the limits (trajectory.csv's grip_force and torque columns).
// Whether the row is within the hand's limits is past_limit's question, below: not whether
// those forces are within them, but whether any forces are.
// In a slide row the holders carry the loads; the slider's push is a wrench they carry too
// (push_past_limit), apart from the loads as holding_force is (trajectory.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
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
  // Why the row is past a limit for one of the entries (past_limit's why, of the first entry
  // past one): "finger 2 normal force 12.3 above its max_normal_force 10 (load 1): …",
  // "load 1 cannot be held by fingers {1,2}"; none: every entry within the limits.
  std::optional<std::string> past_limit;
};

// The force of a load entry in W: m g for a gravity entry, else its force.
Vec2 load_force_W(const Load& load);

// The loads of `model` on the holders (0-based finger indices, each touching in s), the
// object at s.X_WO; requires model.loads not empty. Each entry's limits are decided by
// past_limit (the grip-force solution tried first).
LoadReport load_report(const Model& model, const State& s, const std::vector<int>& holders);

// A wrench the holders carry, and what it is carried within.
struct CarriedLoad {
  std::string name;  // in messages: "load 1", "the slider's push"
  Wrench w_O;        // on the object, moments about O's origin
  double mu = 0.0;   // the friction its contact forces are found with
  // A bound on the holders' total normal force Σ_i (a_i + b_i) (a slide's max_holding_force);
  // none: not bounded.
  std::optional<double> max_total_normal_force;
};

// Why a row is past a limit, and whose limit it is (TrajectoryRow::past_limit): a finger's
// (max_normal_force, max_joint_torque, or a wrench not held at all: a load_limit event) or the
// slide's max_holding_force (a holding_force event).
struct PastLimit {
  enum class Limit : std::uint8_t { finger, holding };
  Limit limit = Limit::finger;
  std::string why;
};

// Whether the holders in s carry `load` within the limits: the one decision of "past a
// limit", for the load entries and a slide's push alike. With x = (a_1, b_1, …) the edge
// coordinates of the holders' forces (at load.mu), finger i's normal force n_i = a_i + b_i
// and its joint torques τ_ij = (p_i − o_ij) × R(θ)(a_i f_i^+ + b_i f_i^-), both linear in x,
// the limit scale (core/limit_scale.h)
//   s* = min s  subject to  W x = −w_ext,  x ≥ 0,
//                           n_i ≤ s N_i,  |τ_ij| ≤ s T_i   (each holder with those limits),
//                           Σ_i n_i ≤ s H                   (load.max_total_normal_force),
// N_i and T_i finger i's max_normal_force and max_joint_torque (model.h), is the least common
// fraction of the limits at which some forces inside the friction cones balance the load. The
// holders carry it within the limits iff s* ≤ 1: iff some forces balance it with every normal
// force, joint torque and the total within its limit — those of least largest normal force
// or any others, weighted by each finger's own limits. So a finger near its limit hands the
// load to one that is not, and a row is past a limit only when no distribution of the forces
// is within them all. `tried` (an x, e.g. the grip-force solution): forces tried first, which
// settle it without the LP when they balance the load within every limit. Past (s* > 1): why,
// named by a limit that binds at the optimum x* (n_i(x*) = s* N_i, …): "finger 2 normal force
// 12.3 above its max_normal_force 10 (load 1): no forces within the friction cones hold it
// within every limit; at best every limit × 1.23", "finger 1 joint 2 torque …", "the holders'
// total normal force … above max_holding_force …" (Limit::holding), and, when nothing
// balances it (s* = +∞), "load 1 cannot be held by fingers {1,2}". None: within.
std::optional<PastLimit> past_limit(const Model& model, const State& s,
                                    const std::vector<int>& holders, const CarriedLoad& load,
                                    std::span<const double> tried = {});

// The slider's push w_O (core/holding_force.h: sliding_wrench) carried by the holders, in a
// slide row: past_limit with the push at mu (as the row's holding_force), the holders' own
// limits and the slide's max_holding_force H on their total normal force (none: not
// bounded), the forces of least largest normal force tried first. The total alone gives
// s* = N*/H, N* the holding force (holding_force.h's LP min 1ᵀx), so a slide with
// max_holding_force and no finger limits is past where N* > H, as it was (to the LP's
// rounding, 1e-9 relative; the holding_force witness of rolling_motion.h still locates where
// N* crosses H between rows). Neither a limit nor a bound: none, without an LP (a push the
// holders cannot balance at all is their loss of force closure, which ends the motion first).
std::optional<PastLimit> push_past_limit(const Model& model, const State& s,
                                         const std::vector<int>& holders, const Wrench& w_O,
                                         std::optional<double> max_holding_force);

}  // namespace fingergait::sim
