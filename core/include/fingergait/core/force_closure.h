// Force closure of a planar grasp from its edge wrenches (sections 2 and 3).
//
// A set of wrenches W = {w_1, …, w_m} ⊂ R³ is force-closure iff it positively spans R³
// (Proposition 2.3), iff no plane E_ij through the origin and two of the w's supports
// their convex hull (Definition 3.1):
//   FACE_ij = SameSign_{m−2}[(w_i × w_j) · w_k, k ≠ i, j]                          (3.2)
//   ForceClosure = ¬ ⋁_{i<j} FACE_ij                                              (3.3)
// SameSign counts a zero with either sign (eq. 3.1), so a grasp exactly on an FC-surface
// is not force-closure.
//
// Exactness. Every verdict here equals the verdict of exact real arithmetic on the given
// doubles: each TSP sign comes from orient3d (exact_sign.h). One reading of Definition
// 3.1 needs stating: E_ij is the plane spanned by w_i and w_j and exists only when they
// are linearly independent. A pair of parallel wrenches spans no plane and is not a
// candidate (read literally, w_i × w_j = 0 would make FACE_ij TRUE and contradict
// Proposition 2.3 for sets such as {±e1, ±e2, ±e3}); a set with no independent pair has
// rank ≤ 1 and is not force-closure. With this reading Definition 3.1 and positive
// spanning agree on every input.
#pragma once

#include <span>

#include "fingergait/core/types.h"

namespace fingergait {

// Definition 3.1 as written: all C(m, 2) planes, each tested against the other m − 2
// wrenches with an early exit. O(m³) in the worst case.
bool force_closure_def31(std::span<const Wrench> w);

// The same verdict in expected O(m): an incremental (Seidel-style) linear program for a
// supporting normal h ≠ 0 with h · w ≥ 0 for every w, in a fixed pseudo-random order.
// h is always kept as the cross product of two exact vectors, so every decision is an
// exact TSP sign; when a wrench violates h, the new h is sought on its plane, a 2-D
// half-plane problem solved by a linear scan. A prefix that admits no h positively spans
// R³ and ends the test early, which is why force-closure sets are the cheap ones.
bool force_closure_fast(std::span<const Wrench> w);

// The test to use: Definition 3.1 for small sets, where its early exits win, the
// incremental test above them. Both give the same verdict.
bool force_closure(std::span<const Wrench> w);

// The Ferrari–Canny L1 margin ε: the radius of the largest origin-centred ball inside the
// convex hull of the wrenches with their moments divided by ρ (the curve's max_radius),
// i.e. the smallest distance from the origin to a facet of CO({[f; τ/ρ]}). Edge forces are
// those of wrench.h (normal component 1), so ε is in units of the normal force. Returns 0
// when the set is not force-closure. Computed in floating point (it is a measure, not a
// decision): O(m⁴) facet enumeration, fine for the m ≤ 48 of practical hands.
double epsilon_l1(std::span<const Wrench> w, double rho);
// epsilon_l1 of a set the caller has found force-closure (force_closure(w) true), without
// testing it again: the same value epsilon_l1 returns for it (fg.fc_batch's rows).
double epsilon_l1_of_force_closure(std::span<const Wrench> w, double rho);
// min(ε, cap) of a force-closure set, cap > 0: the facets no nearer the origin than cap are
// not tested for being facets, so a margin test, ε ≥ cap, costs a fraction of ε itself. Where
// ε < cap it is epsilon_l1_of_force_closure's value exactly.
double epsilon_l1_capped(std::span<const Wrench> w, double rho, double cap);

}  // namespace fingergait
