// The least normal force with which holding contacts balance a wrench, and the wrench of a
// sliding contact (section 7.4: "the force and moment caused by sliding motion can be
// treated like disturbance on the object and can be balanced by finger contacts that form
// force-closure").
//
// A holding contact i with Coulomb friction μ pushes with f_i = a_i f_i^+ + b_i f_i^-,
// a_i, b_i ≥ 0: a force inside its friction sector, spanned by the edge forces f± = n ± μ t
// (wrench.h: normal component 1), so its normal force is a_i + b_i. The holders balance an
// external wrench w_ext on the object when their wrenches cancel it, W x = −w_ext with
// W = [w_1^+ w_1^- … w_m^+ w_m^-] the grasp map (eq. 2.3) and x = (a_1, b_1, …) ≥ 0. The
// least total normal force is the linear program
//   N* = min 1ᵀx   subject to   W x = −w_ext,   x ≥ 0.
// holding_force refuses holders that are not force-closure (core/force_closure.h): +∞,
// since some wrench then cannot be held at all. A force-closure W has rank 3 and holds every
// wrench, and the LP's optimum lies at a basic feasible solution: three linearly
// independent columns B with x_B = W_B⁻¹ (−w_ext) ≥ 0, the other x_j = 0. holding_force
// enumerates the C(2m, 3) bases (4 for two holders), keeps those whose x_B ≥ 0 (to a
// relative 1e-12) and returns the least 1ᵀx_B: exact up to rounding, with no iteration.
#pragma once

#include <span>

#include "fingergait/core/curve.h"
#include "fingergait/core/types.h"

namespace fingergait {

// N* for the holders' edge wrenches w (2m of them, grasp-map order) and the external
// wrench w_ext; +∞ when w is not force-closure. Throws std::invalid_argument for a
// non-finite entry.
double holding_force(std::span<const Wrench> w, const Wrench& w_ext);

// The wrench on the object (moments about O's origin) of a contact at p(u) that slides,
// pushing with normal force f_n ≥ 0 and kinetic friction μ_k on the edge opposite its slip:
//   f = f_n (n(u) − sign(v_t) μ_k t(u)),   w = [f; p(u) ⊗ f],
// with n the inward normal and t the unit tangent (curve.h) and slip_sign = sign(v_t) ∈
// {−1, 0, +1} (0: no slip, no friction).
Wrench sliding_wrench(const Curve& curve, double u, double normal_force, double mu_kinetic,
                      int slip_sign);

}  // namespace fingergait
