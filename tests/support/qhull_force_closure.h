// The convex-hull force-closure test of GraspIt! and Dex-Net, with qhull: a benchmark
// peer and a second independent oracle.
//
// W = {w_1, …, w_m} ⊂ R³ is force-closure iff the origin lies in the interior of the
// convex hull CO(W) (Proposition 2.3, item 4). The test builds CO(W) with qhull
// ("qhull Qt": default merging of coplanar facets, triangulated output) and accepts when
// every facet's hyperplane n·x + d = 0 (|n| = 1, CO(W) on the side n·x + d ≤ 0) has the
// origin strictly inside by a margin:
//   d < −δ   for every facet,   δ = 4 · qh.DISTround + max(qh.max_outside, 0),
// where qh.DISTround is qhull's bound on the roundoff of a point-to-plane distance
// (proportional to the largest coordinate, so δ scales with the data) and qh.max_outside
// the largest distance of an input point above its facet after merging. A set with fewer
// than four wrenches, one with a coordinate shared by all wrenches, or one that qhull finds
// flat (its "initial simplex is flat" error, qh_ERRsingular) is not force-closure: its
// hull has no interior. Like the LP test it is a floating-point oracle:
// sets within about δ of the boundary of the force-closure set may get either verdict.
//
// Throws std::invalid_argument for a non-finite entry and std::runtime_error for any
// other qhull failure. Reentrant (one qhT per call); qhull's messages go to /dev/null.
#pragma once

#include <span>

#include "fingergait/core/types.h"

namespace fingergait::test_support {

bool qhull_force_closure(std::span<const Wrench> w);

}  // namespace fingergait::test_support
