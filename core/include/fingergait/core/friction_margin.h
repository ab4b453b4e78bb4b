// The least friction coefficient at which contacts are force-closure (sections 2 and 3).
//
// Contact i at p_i with unit tangent t_i and inward normal n_i (all in O) has the edge
// wrenches of wrench.h, linear in μ:
//   w_i^±(μ) = A_i ± μ B_i,   A_i = [n_i; p_i ⊗ n_i],   B_i = [t_i; p_i ⊗ t_i].
// For μ' > μ ≥ 0 each friction sector at μ' contains the sector at μ, so the positive span
// of W(μ') = {w_i^±(μ')} contains that of W(μ): force closure is monotone in μ. It is also
// an open condition (a positively spanning set stays so under small perturbations). So the
// μ ≥ 0 at which the contacts are force-closure form [0, ∞), an open ray (μ*, ∞) or
// nothing, and the critical friction coefficient is
//   μ* = inf { μ ≥ 0 : W(μ) is force-closure }:
// the contacts resist every wrench iff μ > μ* (or already at μ = 0).
//
// Where the verdict can change. Whether W(μ) positively spans R³ is decided by the signs of
// its TSPs det[w_a, w_b, w_c] (Definition 3.1; positive spanning is a property of the
// chirotope), and every TSP is a polynomial in μ of degree ≤ 3:
//   two edges of contact i, one of k:
//     det[w_i^+, w_i^-, w_k^s] = −2μ (det[A_i, B_i, A_k] + s μ det[A_i, B_i, B_k]);
//   one edge each of contacts i, j, k:
//     det[A_i + s_i μ B_i, A_j + s_j μ B_j, A_k + s_k μ B_k], a cubic whose μ^r coefficient
//     is the sum over the r-subsets S of {i, j, k} of (Π_{l∈S} s_l) det[C_i, C_j, C_k],
//     C_l = B_l for l ∈ S and A_l otherwise.
// Between consecutive points of (0, ∞) at which one of them changes sign no TSP changes
// sign, so the verdict is constant there: μ* is 0 or one of those points (a root of odd
// multiplicity).
#pragma once

#include <span>

#include "fingergait/core/curve.h"
#include "fingergait/core/types.h"

namespace fingergait {

// The default upper bound of the search: a friction cone of half-angle atan(1e4) =
// 89.994°. Contacts that are not force-closure even there are reported as never
// force-closure (+∞); that is, any grasp whose μ* exceeds every physical friction
// coefficient by four orders of magnitude.
inline constexpr double kMuCriticalBound = 1e4;

// μ* of the contacts at p_O[i] with unit tangent t_O[i] and inward normal n_O[i] (the three
// spans of equal length, as edge_wrenches(p, t, n, μ) takes them), searched in [0, mu_hi].
//
// Method. The sign changes in (0, mu_hi) of the C(2m, 3) TSP polynomials above are found in
// floating point (the cubics by safeguarded Newton on their monotone pieces, started at
// their closed-form roots): at most m(m − 1) + 12 C(m, 3) candidates, 60 for 4 contacts.
// Sorted, they are searched by bisection on the exact test force_closure (force_closure.h)
// at the midpoints between consecutive ones: log2(K + 2) exact tests for K candidates. That
// brackets one candidate r, which is confirmed by the exact test at r·(1 ± 2^−31). If a
// confirmation fails (a root found inaccurately, or missed) the bracket is bisected on the
// exact test instead, in the bit pattern of the doubles so that any scale is reached in at
// most 64 steps.
//
// Guarantee. W(μ) below means the doubles edge_wrenches computes at μ (for the curve
// overload, those of grasp_map(curve, u, μ), bit for bit); every verdict is force_closure's,
// which equals exact arithmetic on those doubles. The result r is
//   +∞  iff W(mu_hi) is not force-closure, or there are fewer than 2 contacts;
//   0   if W(0) is force-closure (possible from 4 contacts on), if W(μ) is force-closure at
//       the least positive double μ (e.g. two exactly antipodal contacts, see below), or if
//       it is force-closure at every μ the bisection tried down to that double;
//   else a value for which the function has evaluated W(μ⁻) not force-closure and W(μ⁺)
//       force-closure at some μ⁻ ≤ r ≤ μ⁺ with μ⁺ − μ⁻ ≤ 1e-9 · r (or μ⁻ = r and μ⁺ the
//       next double, which only happens below 1e-300).
// Because force closure is monotone in μ, μ* (of the doubles W) lies in [μ⁻, μ⁺], so r is
// within 1e-9 relative of it, and W(μ) is force-closure for every μ ≥ r·(1 + 1e-9) and not
// for μ ≤ r·(1 − 1e-9) (as far as rounding μ t_i into W(μ) keeps the monotonicity, which
// can fail only within rounding of μ*). The exact test stays exact for subnormal entries,
// but W(μ) is rounded: where μ t_i or p_i ⊗ f_i underflow (μ below about 1e-300) a μ* of
// 0 may come out as a subnormal.
//
// Cost: 0.5 µs for 2 contacts, 2.2 µs for 3 and 6.2 µs for 4 (random grasps on the ellipse
// (4, 2.5), Release, one core of the bench/README.md machine under the load of other work;
// the timing test in tests/core/friction_margin_test.cpp prints it), in about equal parts
// the root finding and 4–8 exact tests. The bisection fallback costs up to 64 exact tests
// more; in the tests only grasps whose μ* is rounding take it (2 % of the random grasps,
// all on the circle, where μ* is 0 in exact geometry and about 1e-17 in double). A bracket
// from 0 is first tested at the least positive double: where W is force-closure there, the
// bisection would only have halved its way through the subnormals to 0 (a disk's grasps,
// most rows of its runs: 0.67 of the time of the five-finger disk −720°'s replay).
//
// Preconditions: t_O[i] unit and n_O[i] its rotation by +90° (as curve.h forms them), so
// that the friction sectors grow with μ.
//
// Throws std::invalid_argument for spans of different lengths, a non-finite entry, or
// mu_hi not finite and > 0.
double mu_critical(std::span<const Vec2> p_O, std::span<const Vec2> t_O, std::span<const Vec2> n_O,
                   double mu_hi = kMuCriticalBound);

// μ* of the contacts at parameters u on the curve: p = curve.point(u), t = curve.tangent(u)
// and n = R(+90°) t, as edge_wrenches(curve, u, μ) forms them.
double mu_critical(const Curve& curve, std::span<const double> u, double mu_hi = kMuCriticalBound);

}  // namespace fingergait
