// The C-space atlas: C_2 maps and C_3 volumes or slices on a grid (sections 3, 6).
//
// Cell index i stands for u = (i + 0.5) · 2π / N. Values:
//   2 fingers: 1 where (u1, u2) is force-closure, else 0; shape (N, N), index [i1][i2].
//   3 fingers: a bit mask of the FC contact modes of (u1, u2, u3):
//     kPair12 = 1: {1,2} force-closure      kPair13 = 2: {1,3} force-closure
//     kPair23 = 4: {2,3} force-closure      kTriple = 8: {1,2,3} is an FC-3 mode
//   (force-closure with no pair force-closure); 0 = not force-closure. Shape (N, N, N)
//   indexed [i1][i2][i3], or (N, N) indexed [i1][i2] for a slice at fixed u3.
// A cell where two contacts coincide is 0. Gait transition regions (Definition 6.2) are
// the cells in two or more FC-2 sets: popcount(value & 7) ≥ 2.
//
// The sweep is exact in the sense of force_closure.h: each cell's verdict is that of exact
// arithmetic on the double-precision edge wrenches at its cell centre. The edge wrenches
// at the N grid values are computed once; per 3-finger cell only the eight 3-contact TSPs
// are evaluated (the twelve 2-contact TSP signs and the pair verdicts come from N × N
// tables), and all cores share the work.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "fingergait/core/curve.h"

namespace fingergait {

enum AtlasBits : std::uint8_t { kPair12 = 1, kPair13 = 2, kPair23 = 4, kTriple = 8 };

inline constexpr int kAtlasMinRes = 2;
inline constexpr int kAtlasMaxRes2 = 16384;  // 2 fingers: N² cells
inline constexpr int kAtlasMaxRes3 = 1024;   // 3 fingers: N³ cells (1 GiB)

struct AtlasRequest {
  int fingers = 2;                 // 2 or 3
  int res = 256;                   // N
  std::optional<double> slice_u3;  // 3 fingers only: fixed u3
  int threads = 0;                 // 0: all hardware threads
};

struct AtlasCounts {
  std::uint64_t cells = 0;
  std::uint64_t force_closure = 0;        // value ≠ 0
  std::array<std::uint64_t, 4> by_bit{};  // cells with bit 1, 2, 4, 8 set
  std::uint64_t gait_transition = 0;      // popcount(value & 7) ≥ 2
};

struct Atlas {
  std::vector<std::size_t> shape;
  std::vector<std::uint8_t> cells;  // C order (row-major) over shape
  AtlasCounts counts;
};

// Called now and then from the calling thread with the fraction of cells done (0 while the
// cells' memory is made: a volume of 1024³ is 1 GiB, seconds of page faults), so that a
// caller polling for Ctrl-C in it hears of it within a block or a row. It may throw to
// abandon the sweep: the other threads stop after their current row and the exception
// reaches compute_atlas's caller.
using ProgressFn = std::function<void(double fraction)>;

// Throws InputError for fingers ∉ {2, 3}, N out of range, a slice with 2 fingers or a
// non-finite slice value, or μ not positive and finite: what compute_atlas refuses.
void check_atlas_request(double mu, const AtlasRequest& request);

// Throws as check_atlas_request.
Atlas compute_atlas(const Curve& curve, double mu, const AtlasRequest& request,
                    const ProgressFn& progress = {});

// The u of cell i at resolution N: (i + 0.5) · 2π / N.
inline double atlas_cell_u(int i, int n) { return (i + 0.5) * kTwoPi / n; }

}  // namespace fingergait
