// The grip force: the least largest normal force with which touching contacts balance an
// external wrench.
//
// Contact i pushes with f_i = a_i f_i^+ + b_i f_i^-, a_i, b_i ≥ 0, a force inside its
// friction sector at μ spanned by the edge forces f± = n ± μ t (wrench.h: normal component
// 1), so its normal force is a_i + b_i. With W = [w_1^+ w_1^- … w_m^+ w_m^-] the grasp map
// (eq. 2.3) and x = (a_1, b_1, …, a_m, b_m), the contacts balance the external wrench w_ext
// when W x = −w_ext, and the grip force is the linear program
//   z* = min z   subject to   W x = −w_ext,   x ≥ 0,   a_i + b_i ≤ z for every i.
// Unlike holding_force.h (the least total normal force, refused unless force-closure), the
// contacts need not be force-closure: z* is finite iff −w_ext lies in the cone W x, x ≥ 0.
//
// Frames. Wrenches are [f_x, f_y, τ] in the object frame O with moments about O's origin,
// w = [f; p ⊗ f] (types.h, wrench.h), and w_ext must be given the same way. A load known in
// the world frame (gravity, say) is rotated into O by the caller: f_O = R_OW f_W, and
// τ = p_OC ⊗ f_O for a force applied at C (the planar moment is invariant under rotation,
// so one computed in W about O's origin may be kept; the force must be rotated).
//
// Method. Write y = −w_ext and T_i = conv{0, w_i^+, w_i^-}: contact i's wrenches with normal
// force at most z form z T_i, so
//   z* = min { z : y ∈ z P },   P = T_1 + … + T_m (Minkowski sum),
// the gauge of y in P. The ray from 0 through y leaves P through a facet of P (dimension
// d − 1, d = rank W) with outward normal h, h · y > 0. That facet is the sum of the faces of
// the T_i that h maximises, and y / z* lies in one of its cells: every contact on a vertex
// of its T_i (0, w_i^+ or w_i^-) but d − 1 edge directions, from two contacts or from one
// contact's triangle. So h is the cross product of two edges of the T_i (d = 3), the
// perpendicular of one (d = 2), or ±1 (d = 1). For each such h, both signs, with the other
// contacts on the vertices h maximises (every one of them where several tie, to a relative
// 1e-9), the cell is a d × d linear system for z and the edge coordinates; z* is the least
// z among the cells whose solution is feasible (x ≥ 0, a_i + b_i ≤ z, to a relative 1e-10).
// In rank 3 that is m triangle normals and 9 C(m, 2) edge pairs, 58 for m = 4, each with
// 2m dot products and usually at most one 3 × 3 solve.
//
// Exactness. Whether w_ext can be balanced at all is decided exactly on the given doubles
// (orient3d, exact_sign.h): −w_ext ∈ cone(W) iff W is force-closure (force_closure.h) or
// no plane through two columns of W with every column on one side has −w_ext strictly on
// the other; in rank 2 or 1 the same in the span of W, which must contain −w_ext exactly.
// z* and x are then computed in floating point as above: up to rounding in the d × d
// solves and the 1e-10 feasibility tolerance (GLPK's simplex agrees to 1e-13 relative on
// the random grasps of tests/core/grip_force_test.cpp). Should rounding leave no cell
// within the tolerance where w_ext is exactly balanceable, the least infeasible cell is
// returned (and +∞ if no cell's system could be solved at all).
//
// Cost: 0.9 µs for 2 contacts, 2.3 µs for 3 and 4.6 µs for 4 on force-closure grasps with
// random loads (ellipse (4, 2.5), μ = 0.5, Release, one core of the bench/README.md machine
// under the load of other work; printed by the test's timing); a load the exact cone test
// refuses costs less. Ties (symmetric data) multiply the cells tried; the design range is
// m ≤ 4, and m + 9 C(m, 2) normals grow as m².
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/types.h"

namespace fingergait {

struct GripForce {
  // z*, the largest normal force of x (so z* = max_i (a_i + b_i) exactly); +∞ when the
  // contacts cannot balance w_ext.
  double grip = std::numeric_limits<double>::infinity();
  // x = (a_1, b_1, …, a_m, b_m) ≥ 0 with W x = −w_ext (to rounding), grasp-map order;
  // empty when infeasible.
  std::vector<double> x;
  // The contact forces f_i = a_i f_i^+ + b_i f_i^- in O, one per contact (the force parts
  // of a_i w_i^+ + b_i w_i^-); empty when infeasible.
  std::vector<Vec2> f_O;

  bool feasible() const { return std::isfinite(grip); }
};

// z* for the edge wrenches w (2m of them, grasp-map order: w_1^+, w_1^-, …) and the external
// wrench w_ext_O on the object (moments about O's origin). w_ext_O = 0 gives z* = 0, x = 0.
// Throws std::invalid_argument for an odd number of wrenches or a non-finite entry.
GripForce grip_force(std::span<const Wrench> w, const Wrench& w_ext_O);

// The same for the contacts at parameters u on the curve with friction μ ≥ 0: w =
// grasp_map(curve, u, mu). Throws std::invalid_argument for a non-finite u, or μ not finite
// and ≥ 0.
GripForce grip_force(const Curve& curve, std::span<const double> u, double mu,
                     const Wrench& w_ext_O);

}  // namespace fingergait
