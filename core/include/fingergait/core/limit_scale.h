// The limit scale: the least common fraction of their limits at which contacts balance an
// external wrench — whether any contact forces inside the friction cones balance it with
// every limited quantity within its limit.
//
// Contact i pushes with f_i = a_i f_i^+ + b_i f_i^-, a_i, b_i ≥ 0, inside its friction sector
// (wrench.h; grip_force.h), and the contacts balance w_ext when W x = −w_ext, W the grasp map
// (eq. 2.3) and x = (a_1, b_1, …, a_m, b_m). A limited quantity is linear in x: a contact's
// normal force a_i + b_i, a joint torque τ = a_i c^+ + b_i c^- of the finger pushing at
// contact i, the holders' total normal force 1ᵀx. With each such quantity divided by its
// limit, row k of G holds its coefficients: g_kᵀx ≤ 1 is "within limit k" (a two-sided limit,
// |τ| ≤ T, is two rows, τ/T and −τ/T). The limit scale is the linear program
//   s* = min s   subject to   W x = −w_ext,   x ≥ 0,   G x ≤ s 1,   s ≥ 0,
// the least s for which some balancing forces have every limited quantity within s times its
// limit. The contacts can balance w_ext within every limit iff s* ≤ 1; s* = +∞ when no x ≥ 0
// balances it at all, and s* = 0 for w_ext = 0 or G without rows (when balanced). Unlike a
// feasibility test it says how far off the limits are, and which bind: at the optimum the
// rows with g_kᵀx = s*.
//
// Method: the LP in (x, s), 2m + 1 variables, 3 equalities and one inequality per row of G,
// solved by the two-phase dense simplex method with Bland's rule (core/src/dense_simplex.h),
// to about 1e-9 relative (feasibility of phase 1 to 1e-9; checked against GLPK in
// tests/core/limit_scale_test.cpp). Cost: 3.5–4.5 µs a grasp on average over that test's
// random grasps (2–4 contacts, up to 5m + 1 rows of G; Release, one core of the bench/README.md
// machine), about 1 µs for three contacts and a single row (bench/sim_bench.cpp:
// BM_Roll_ThreeFingers_Limited).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <span>
#include <vector>

#include "fingergait/core/types.h"

namespace fingergait {

struct LimitScale {
  double scale = std::numeric_limits<double>::infinity();  // s*; +∞: w_ext not balanced
  // The optimal x = (a_1, b_1, …) ≥ 0 (grasp-map order), empty when not balanced.
  std::vector<double> x;

  bool within() const { return scale <= 1.0; }
};

// s* for the edge wrenches w (2m of them, grasp-map order: w_1^+, w_1^-, …), the external
// wrench w_ext_O on the object (moments about O's origin) and the limit rows G (one row per
// limited quantity over its limit, 2m columns). Throws std::invalid_argument for an odd
// number of wrenches, G with other than 2m columns, or a non-finite entry.
LimitScale limit_scale(std::span<const Wrench> w, const Wrench& w_ext_O, const Eigen::MatrixXd& G);

}  // namespace fingergait
