// An LP force-closure test with GLPK, independent of Definition 3.1: the reference the
// TSP-based tests are checked against, and a benchmark peer.
//
// Formulation. W = {w_1, …, w_m} ⊂ R³ positively spans R³ (Proposition 2.3, item 2) iff
//   rank W = 3  and  there is c ∈ R^m with W c = 0 and every c_i > 0,
// i.e. iff rank W = 3 and the LP
//   t* = max t   subject to   W c = 0,   Σ_i c_i = 1,   c_i − t ≥ 0,   c_i ≥ 0,  t free
// is feasible with t* > 0. (If W c = 0 with c > 0 and rank W = 3, any x is x = W a and
// x = W (a + s c) with a + s c > 0 for s large; conversely a positively spanning set
// writes −Σ w_i as a positive combination, giving c > 0.) The LP is infeasible exactly
// when W has no nonzero nonnegative null vector (W lies in an open half-space); t* ≤ 1/m.
//
// Scale and tolerance. Zero wrenches are dropped and every other column is divided by its
// Euclidean norm first; positive spanning is invariant under positive column scaling, so
// the test is scale-free. Then
//   rank W = 3  ⇔  σ_3 > 1e-9 · σ_1           (singular values of the normalised W)
//   t* > 0      ⇔  min_i c_i > 1e-9           (c the LP's optimal solution, Σ c = 1)
// with GLPK's primal and dual feasibility tolerances tightened to 1e-11. A set within
// about 1e-9 (relative) of the boundary of the force-closure set may get either verdict:
// this is a floating-point oracle, reliable away from FC-surfaces and on small-integer
// data, where boundary cases have t* = 0 exactly.
//
// Throws std::invalid_argument for a non-finite entry and std::runtime_error when GLPK
// reports a failure other than infeasibility. Thread-safe (GLPK 5 keeps its environment
// per thread); GLPK's terminal output is switched off.
#pragma once

#include <Eigen/Core>
#include <span>

#include "fingergait/core/types.h"

namespace fingergait::test_support {

bool lp_force_closure(std::span<const Wrench> w);

// The LP's optimal t* for the normalised, zero-free columns; −1 when the LP is
// infeasible. Exposed for tests and for reporting how far a set is from the boundary.
double lp_force_closure_margin(std::span<const Wrench> w);

// The same LP solved by GLPK's rational simplex (glp_exact, warm-started by the floating
// one): t* exactly for the normalised columns (doubles), −1 when the LP is infeasible. Near
// the boundary the floating simplex can report GLP_NOFEAS for a feasible margin LP whose
// solution has an entry below about 1e-5 (seen on two-contact grasps close to μ*); this one
// cannot. Slow (rational arithmetic): for the grasps on which the floating verdict is in
// doubt.
double lp_force_closure_margin_exact(std::span<const Wrench> w);

// The reference for core/holding_force.h: min 1ᵀx subject to W x = −w_ext, x ≥ 0, solved
// by GLPK's primal simplex (tolerances 1e-11); +∞ when it is infeasible. Independent of
// the force-closure test: it answers for any W.
double lp_holding_force(std::span<const Wrench> w, const Wrench& w_ext);

// The reference for core/grip_force.h, formulated for GLPK on its own: columns x_1 … x_2m
// ≥ 0 (contact i's a_i, b_i are x_{2i−1}, x_{2i}) and z ≥ 0, rows
//   W x = −w_ext            (3 fixed rows)
//   x_{2i−1} + x_{2i} − z ≤ 0 (one upper-bounded row per contact)
// minimising z, by GLPK's primal simplex (tolerances 1e-11): z*, or +∞ when infeasible.
// w holds 2m wrenches; throws std::invalid_argument for an odd count or a non-finite entry.
double lp_grip_force(std::span<const Wrench> w, const Wrench& w_ext);

// The reference for core/limit_scale.h, for GLPK on its own: columns x_1 … x_2m ≥ 0 and s ≥ 0,
// rows W x = −w_ext (3 fixed rows) and G_k x − s ≤ 0 (one upper-bounded row per row of G),
// minimising s by GLPK's primal simplex (tolerances 1e-11): s*, or +∞ when infeasible.
double lp_limit_scale(std::span<const Wrench> w, const Wrench& w_ext, const Eigen::MatrixXd& G);

// Whether some forces inside the friction cones balance w_ext with every limited quantity
// within its limit, as a pure feasibility LP with no objective and the rows as the caller
// states them, unscaled: x ≥ 0, W x = −w_ext, L x ≤ limits (L: one row per quantity, its
// coefficients in x; limits > 0). GLPK's primal simplex, tolerances 1e-11.
bool lp_within_limits(std::span<const Wrench> w, const Wrench& w_ext, const Eigen::MatrixXd& L,
                      const Eigen::VectorXd& limits);

}  // namespace fingergait::test_support
