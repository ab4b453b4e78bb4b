// Seeded random grasps and wrench sets for tests and benchmarks.
//
// Every generator takes the caller's std::mt19937_64, which the caller seeds explicitly;
// nothing here seeds itself. The generators map the engine's 64-bit outputs to numbers
// with their own arithmetic (not std::uniform_*_distribution, whose algorithms the
// standard leaves to the library), so a seed gives the same sets on every platform.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "fingergait/core/types.h"

namespace fingergait::test_support {

using Rng = std::mt19937_64;

// A double uniform in [0, 1) with 53 random bits.
double uniform01(Rng& rng);
// An integer uniform in [lo, hi] (lo ≤ hi; bias below 2^−40 for the small ranges used here).
int uniform_int(Rng& rng, int lo, int hi);

// n contact parameters u_i ∈ [0, 2π) whose circular distances are all ≥ min_separation
// (up to the rounding of one addition), uniform over all such configurations and in
// random order. Throws std::invalid_argument unless n ≥ 1, min_separation ≥ 0 and
// n · min_separation < 2π.
std::vector<double> random_contacts(Rng& rng, int n, double min_separation);

// One entry of `mus`, uniformly (mus not empty).
double random_mu(Rng& rng, std::span<const double> mus);

struct RandomGrasp {
  std::vector<double> q;  // contact parameters (u_1, …, u_n)
  double mu = 0.0;
};
RandomGrasp random_grasp(Rng& rng, int n, double min_separation, std::span<const double> mus);

// The grasp map (eq. 2.3) of contacts q on the ellipse p(u) = (a cos u, b sin u), computed
// here independently of core/: t = normalised p'(u), n = (−t_y, t_x), f± = n ± μ t,
// w± = [f±; p_x f±_y − p_y f±_x], ordered w_1^+, w_1^-, …, w_n^+, w_n^-.
std::vector<Wrench> ellipse_grasp_map(double a, double b, double mu, std::span<const double> q);

// m wrenches with independent integer entries in [lo, hi]: with the default [−2, 2],
// highly degenerate (zero vectors, parallel pairs, coplanar triples, exact zero TSPs).
std::vector<Wrench> random_integer_wrenches(Rng& rng, int m, int lo = -2, int hi = 2);

// m ≥ 4 wrenches exactly on the boundary of the force-closure set: some of them lie in a
// plane h · x = 0 and positively span that plane, the rest satisfy h · x > 0. Their
// positive span is the closed half-space h · x ≥ 0, so the set is not force-closure, and
// moving one in-plane wrench off the plane to h · x < 0 would make it force-closure.
// Integer entries, scaled by exact dyadic factors; every TSP is exact in double.
std::vector<Wrench> random_boundary_wrenches(Rng& rng, int m);

// m ≥ 3 wrenches with dyadic entries k / 1024, |k| ≤ 1024, of which one is exactly a
// linear combination α w_i + β w_j (α, β small nonzero integers) of two others: the set
// lies on the FC-surface (w_i × w_j) · w_k = 0 and may or may not be force-closure.
std::vector<Wrench> random_coplanar_wrenches(Rng& rng, int m);

}  // namespace fingergait::test_support
