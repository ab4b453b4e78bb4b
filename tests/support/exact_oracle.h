// Definition 3.1 evaluated entirely in exact rational arithmetic (GMP): the reference
// verdict that every fast test must reproduce.
//
// Each double is converted to an mpq_class, which is exact, and every cross product, dot
// product and sign is computed exactly. With the project's reading of Definition 3.1
// (force_closure.h):
//   n_ij = w_i × w_j; the plane E_ij exists only when n_ij ≠ 0 (w_i, w_j linearly
//   independent); parallel or zero pairs are skipped.
//   FACE_ij = TRUE iff (w_i × w_j) · w_k ≥ 0 for all k ≠ i, j, or ≤ 0 for all k ≠ i, j
//   (eq. 3.1–3.2: a zero counts with either sign).
//   ForceClosure = ¬ ⋁_{i<j, n_ij ≠ 0} FACE_ij, and FALSE when no pair is independent
//   (eq. 3.3).
// O(m³) exact operations in the worst case; meant for tests, not for speed.
// Throws std::invalid_argument for a non-finite entry.
#pragma once

#include <span>

#include "fingergait/core/types.h"

namespace fingergait::test_support {

bool exact_force_closure(std::span<const Wrench> w);

// sign((a × b) · c) ∈ {−1, 0, +1} of the exact real number defined by the doubles.
int exact_tsp_sign(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace fingergait::test_support
