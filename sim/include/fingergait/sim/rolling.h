// Rolling and sliding phases: the commanded object motion, and the rolling or sliding of
// each fingertip on it.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "fingergait/core/curve.h"
#include "fingergait/core/pose.h"
#include "fingergait/sim/model.h"

namespace fingergait::sim {

// The quintic profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ of rolls, slides and gaits, τ clamped to
// [0, 1], its rate s'(τ) = 30τ²(1 − τ)², and its inverse τ(s) on [0, 1]: s is strictly
// increasing there, so τ(s) is found by bisection to the last bit.
double quintic_profile(double tau);
double quintic_profile_rate(double tau);
double quintic_profile_inverse(double s);

// The commanded object motion of a roll phase: from X_WO(t_0) the object turns by Δθ about
// the world point c and translates by d, with the quintic profile
//   s(τ) = 10τ³ − 15τ⁴ + 6τ⁵,  τ = (t − t_0)/T ∈ [0, 1]   (s, ṡ, s̈ vanish at both ends):
//   θ(t) = θ_0 + Δθ s,   p_WO(t) = c + R(Δθ s)(p_WO(t_0) − c) + d s.
struct ObjectMotion {
  Pose2 X_WO0;
  double t0 = 0.0;
  double duration = 1.0;
  double rotation = 0.0;
  Vec2 center = Vec2::Zero();
  Vec2 translation = Vec2::Zero();

  Pose2 pose(double t) const;
  Twist2 twist(double t) const;
  // The twist per unit profile rate, twist(t) = ṡ(t) · twist_per_rate(t): the direction of
  // the motion, defined at its ends too (where ṡ = 0).
  Twist2 twist_per_rate(double t) const;
};

// The commanded contact path of a slide phase: from u_0 at t_0 to u_1 with the same profile,
//   u(t) = u_0 + (u_1 − u_0) s(τ),   u̇(t) = (u_1 − u_0) s'(τ) / T.
struct ContactPath {
  double u0 = 0.0;
  double u1 = 0.0;
  double t0 = 0.0;
  double duration = 1.0;

  double u(double t) const;
  double udot(double t) const;
};

// Where a slide from u_0 to the point u of the curve ends on its path: u itself when
// |u − u_0| ≤ π, else u − 2πk, the k that brings it within π of u_0 (u and u ± 2π are the
// same point, and a slide goes the shorter way around).
double slide_end(double u0, double u);

// One circular fingertip rolling without slipping on the object.
//
// The contact is at p_O(u); the tip centre must stay on the offset curve
//   c_W = X_WO (p_O(u) − r n_O(u)),
// whose velocity is that of the object's material point there plus the rolling term,
//   ċ = v_O + ω_O J (c_W − p_WO) + R(θ) σ (1 + rκ_o) t_O(u) · u̇,     σ = |p_O'(u)|,
// (dn/ds = −κ t for the inward normal) and the contact equations (C.1)-(C.2) with v_t = 0,
// κ_f = 1/r, ds_o/dt = σ u̇, solved for the relative rotation (contact_equations.h:
// contact_motion_from_object_rate), give the tip's turning rate
//   φ̇_3 = ω_O + ω_rel = ω_O + (1/r + κ_o) σ u̇.
// With J_q the finger Jacobian of (c, φ_3) (hand.h): J_q q̇ = [ċ; φ̇_3] = a + b u̇, so
// q̇ = g + h u̇ with g = J_q⁻¹ a, h = J_q⁻¹ b. The one free rate per finger, u̇, is
// resolved by minimising |q̇|² + w (σ u̇)² (w = rolling_weight ≥ 0):
//   u̇ = −(g · h) / (h · h + w σ²).
// The contact on the tip moves by (C.2): r ψ̇ = ds_f/dt = −σ u̇.
// The rates are undefined where J_q is singular or where the rolling term vanishes:
//   det J_q = l_1 l_2 sin q_2 ≈ 0   (throws RollingSingularity, kinematic), and
//   κ_f + κ_o = 1/r + κ_o ≈ 0        (b = 0: throws RollingSingularity, contact),
// the first when |sin q_2| < kSingularSin, the second when (κ_f + κ_o) ρ < kSingularKappa
// with ρ the curve's largest radius.
inline constexpr double kSingularSin = 1e-9;
inline constexpr double kSingularKappa = 1e-9;

class RollingSingularity : public std::domain_error {
 public:
  enum class Kind { kinematic, contact };
  RollingSingularity(Kind kind, const std::string& what) : std::domain_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

struct RollingRates {
  std::array<double, 3> qdot{};
  double udot = 0.0;
  double psidot = 0.0;
};
RollingRates rolling_rates(const FingerModel& finger, const std::array<double, 3>& q,
                           const Curve& curve, double u, const Pose2& X_WO, const Twist2& V_WO,
                           double rolling_weight);

// One circular fingertip sliding on the object along a commanded path u(t).
//
// The tip centre stays on the same offset curve as a rolling tip's, so with u̇ now given,
//   ċ = v_O + ω_O J (c_W − p_WO) + R(θ) σ (1 + rκ_o) t_O(u) · u̇,   φ̇_3 = ω_O + ω_rel,
// and the free rate is the tip's rotation relative to the object, ω_rel:
// J_q q̇ = a' + e_3 ω_rel, q̇ = g + h ω_rel with g = J_q⁻¹ a', h = J_q⁻¹ e_3, resolved by
// minimising |q̇|² + w (r ω_rel)² (w = rolling_weight ≥ 0; w → ∞: the tip does not turn
// relative to the object):
//   ω_rel = −(g · h) / (h · h + w r²).
// With ds_o/dt = σ u̇ and ω_rel known, (C.1)-(C.2) give the slip and the contact's motion
// on the tip (contact_motion_from_rotation, contact_equations.h):
//   ds_f/dt = (κ_o ds_o/dt − ω_rel) / κ_f,   v_t = −ds_o/dt − ds_f/dt,   r ψ̇ = ds_f/dt,
// v_t the velocity of the tip's material point at C relative to the object's, along the
// tip's counter-clockwise tangent t_F = −t_O. Undefined, and thrown as RollingSingularity,
// where a roll's rates are.
struct SlidingRates {
  std::array<double, 3> qdot{};
  double udot = 0.0;  // the commanded rate
  double psidot = 0.0;
  double omega_rel = 0.0;
  double v_t = 0.0;
};
SlidingRates sliding_rates(const FingerModel& finger, const std::array<double, 3>& q,
                           const Curve& curve, double u, double udot, const Pose2& X_WO,
                           const Twist2& V_WO, double rolling_weight);

// The constraint residual of a finger in contact: the integrated contact coordinates
// (u, ψ) and the kinematics describe the same contact twice. The largest of
//   |c(q) + r e(φ_3 + ψ) − X_WO p_O(u)|     the contact points' distance,
//   r · ∠(e(φ_3 + ψ), R(θ) n_O(u))           the normals' misalignment, as a length,
//   |s_o(u_0 → u) + r (ψ − ψ_0)|             the no-slip arc-length balance since the
//                                            phase began at (u_0, ψ_0),
// with e(α) = (cos α, sin α). A sliding contact's arcs do not balance: by (C.1)-(C.2)
// ds_o/dt + ds_f/dt = −v_t, so its third term is |s_o(u_0 → u) + r (ψ − ψ_0) + δ| with
// δ = ∫ v_t dt the slip since the phase began (slip; 0 for a rolling contact).
double contact_residual(const FingerModel& finger, const std::array<double, 3>& q,
                        const Curve& curve, const Pose2& X_WO, const Contact& contact,
                        const Contact& at_phase_start, double slip = 0.0);

}  // namespace fingergait::sim
