#include "fingergait/core/atlas.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <string>
#include <thread>

#include "exact_sign_internal.h"
#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"

namespace fingergait {
namespace {

// The edge wrenches at a set of contact parameters, with the cross products w^+ × w^-
// that the 2-contact TSPs (4.1), (4.2) need.
struct Contacts {
  std::vector<Wrench> plus, minus;
  std::vector<CrossWithBound> own;  // w^+ × w^-
  bool in_range = true;             // all entries inside the filter's range

  void add(const Curve& curve, double u, double mu) {
    const EdgeWrenches e = edge_wrenches(curve, u, mu);
    plus.push_back(e.plus);
    minus.push_back(e.minus);
    own.push_back(cross_with_bound(e.plus, e.minus));
    in_range = in_range && internal::in_filter_range(e.plus) && internal::in_filter_range(e.minus);
  }
  const Wrench& edge(int i, int s) const {
    FINGERGAIT_ASSERT(i >= 0 && static_cast<std::size_t>(i) < plus.size() && (s == 0 || s == 1));
    return s == 0 ? plus[i] : minus[i];
  }
};

int exact_tsp(const CrossWithBound& ab, const Vec3& a, const Vec3& b, const Vec3& c,
              bool in_range) {
  if (in_range) {
    const int s = internal::tsp_sign_filtered(ab, c);
    if (s != 2) return s;
  }
  return internal::sign_past_filter(ab, a, b, c);
}

// Signs of the two 2-contact TSPs of contact i against contact j:
//   A = sign [w_i^+ × w_i^-] · w_j^+  (4.1),   B = sign [w_i^+ × w_i^-] · w_j^-  (4.2).
struct PairSign {
  std::int8_t a = 0, b = 0;
};

PairSign pair_sign(const Contacts& ci, int i, const Contacts& cj, int j) {
  FINGERGAIT_ASSERT(i >= 0 && static_cast<std::size_t>(i) < ci.own.size());
  FINGERGAIT_ASSERT(j >= 0 && static_cast<std::size_t>(j) < cj.plus.size());
  const bool r = ci.in_range && cj.in_range;
  return {static_cast<std::int8_t>(exact_tsp(ci.own[i], ci.plus[i], ci.minus[i], cj.plus[j], r)),
          static_cast<std::int8_t>(exact_tsp(ci.own[i], ci.plus[i], ci.minus[i], cj.minus[j], r))};
}

// A pair (i, j) is force-closure iff its four TSPs, in the order
//   det[w_i^+, w_i^-, w_j^+], det[w_i^+, w_i^-, w_j^-], det[w_i^+, w_j^+, w_j^-],
//   det[w_i^-, w_j^+, w_j^-] = A(i,j), B(i,j), A(j,i), B(j,i),
// have the signs (s, −s, s, −s), s = ±1: the six faces of Definition 3.1 on four wrenches
// reduce to exactly this (and four wrenches that span R³ positively have every three
// independent, so a zero TSP means not force-closure).
bool pair_fc(PairSign ij, PairSign ji) {
  return ij.a != 0 && ij.b == -ij.a && ji.a == ij.a && ji.b == -ij.a;
}

// SameSign over contact i's four TSPs against contacts j and k: the plane of w_i^± supports
// the other four wrenches (FACE of that pair is TRUE).
bool own_plane_supports(PairSign ij, PairSign ik) {
  const int pos = (ij.a > 0) + (ij.b > 0) + (ik.a > 0) + (ik.b > 0);
  const int neg = (ij.a < 0) + (ij.b < 0) + (ik.a < 0) + (ik.b < 0);
  return pos == 0 || neg == 0;
}

// Definition 3.1 on the six wrenches (w_1^+, w_1^-, w_2^+, w_2^-, w_3^+, w_3^-) = v_0…v_5
// from the signs of the 20 TSPs det[v_p, v_q, v_r], p < q < r. Face (p, q) tests the four
// det[v_p, v_q, v_k], k ∉ {p, q}, each ± a sorted-triple TSP.
class SixFaces {
 public:
  SixFaces() {
    int t = 0;
    for (int p = 0; p < 6; ++p)
      for (int q = p + 1; q < 6; ++q)
        for (int r = q + 1; r < 6; ++r) triple_[p][q][r] = t++;
    int f = 0;
    for (int p = 0; p < 6; ++p) {
      for (int q = p + 1; q < 6; ++q, ++f) {
        for (int k = 0; k < 6; ++k) {
          if (k == p || k == q) continue;
          // det[v_p, v_q, v_k]: sort (p, q, k); k < p is two transpositions... count them.
          int s[3] = {p, q, k};
          bool odd = false;
          for (int x = 0; x < 3; ++x)
            for (int y = x + 1; y < 3; ++y)
              if (s[x] > s[y]) odd = !odd;
          std::sort(s, s + 3);
          const std::uint32_t bit = 1u << triple_[s[0]][s[1]][s[2]];
          mask_[f] |= bit;
          if (odd) flip_[f] |= bit;
        }
      }
    }
    FINGERGAIT_DEMAND(t == 20 && f == 15);
  }
  int index(int p, int q, int r) const { return triple_[p][q][r]; }
  // pos, neg: bit t set when TSP t is > 0 (< 0). Returns the verdict, or −1 when some face
  // has all four TSPs zero (a parallel pair may be involved: the caller decides).
  int force_closure(std::uint32_t pos, std::uint32_t neg) const {
    FINGERGAIT_ASSERT((pos & neg) == 0 && (pos | neg) < (1u << 20));
    for (int f = 0; f < 15; ++f) {
      const std::uint32_t p = ((pos & ~flip_[f]) | (neg & flip_[f])) & mask_[f];
      const std::uint32_t n = ((neg & ~flip_[f]) | (pos & flip_[f])) & mask_[f];
      if (p == 0 && n == 0) return -1;
      if (p == 0 || n == 0) return 0;
    }
    return 1;
  }

 private:
  int triple_[6][6][6]{};
  std::uint32_t mask_[15]{};
  std::uint32_t flip_[15]{};
};

const SixFaces& six_faces() {
  static const SixFaces faces;
  return faces;
}

// Runs body(row) for row = 0 … rows−1 on `threads` threads, the calling thread among
// them; it reports progress between its own rows.
template <class Body>
void parallel_rows(int rows, int threads, const ProgressFn& progress, Body body) {
  FINGERGAIT_DEMAND(rows >= 0 && threads >= 1);
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  auto work = [&](bool report) {
    for (int r = next++; r < rows; r = next++) {
      body(r);
      const int finished = ++done;
      if (!report) continue;
      try {
        progress(static_cast<double>(finished) / rows);
      } catch (...) {
        next = rows;  // the others stop after their current row
        throw;
      }
    }
  };
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, false);
  work(static_cast<bool>(progress));
  for (auto& t : pool) t.join();
  if (progress) progress(1.0);
}

}  // namespace

void check_atlas_request(double mu, const AtlasRequest& req) {
  if (!(mu > 0.0) || !std::isfinite(mu))
    throw InputError("mu must be a positive finite number, got " + format_double(mu));
  if (req.fingers != 2 && req.fingers != 3)
    throw InputError("--fingers must be 2 or 3, got " + std::to_string(req.fingers));
  const int max_res = req.fingers == 2 || req.slice_u3 ? kAtlasMaxRes2 : kAtlasMaxRes3;
  if (req.res < kAtlasMinRes || req.res > max_res)
    throw InputError("--res must be between " + std::to_string(kAtlasMinRes) + " and " +
                     std::to_string(max_res) + ", got " + std::to_string(req.res));
  if (req.slice_u3 && req.fingers != 3) throw InputError("--slice needs --fingers 3");
  if (req.slice_u3 && !std::isfinite(*req.slice_u3))
    throw InputError("--slice must be a finite number");
}

namespace {

// The tables against the third contact of a slice at u3 (empty for a volume, whose third
// contact is the grid again): sign3[i] = (A(i,3), B(i,3)), sign3r[i] = (A(3,i), B(3,i)),
// pair3 the verdicts, coincide3 whether grid contact i is the third contact.
struct SliceTables {
  std::vector<PairSign> sign3, sign3r;
  std::vector<std::uint8_t> pair3, coincide3;

  SliceTables(const Contacts& grid, const Contacts* third, std::size_t nn)
      : sign3(third ? nn : 0),
        sign3r(third ? nn : 0),
        pair3(third ? nn : 0),
        coincide3(third ? nn : 0) {
    if (third == nullptr) return;
    FINGERGAIT_DEMAND(third->plus.size() == 1 && grid.plus.size() == nn);
    for (std::size_t i = 0; i < nn; ++i) {
      const int ii = static_cast<int>(i);
      sign3[i] = pair_sign(grid, ii, *third, 0);
      sign3r[i] = pair_sign(*third, 0, grid, ii);
      coincide3[i] = grid.plus[i] == third->plus[0] && grid.minus[i] == third->minus[0];
      pair3[i] = !coincide3[i] && pair_fc(sign3[i], sign3r[i]);
    }
  }
};

// The value of a three-finger cell from the pair tables (sign2, pair: the grid against
// itself), the third contact's (the grid again or a slice's) and the FC-3 test.
struct TripleCell {
  const Contacts& grid;
  const Contacts& c3;
  const std::vector<PairSign>& sign2;
  const std::vector<std::uint8_t>& pair;
  const SliceTables& t3;
  bool slice;
  std::size_t nn;
  const SixFaces& faces = six_faces();
  bool in_range = grid.in_range && c3.in_range;

  PairSign s13(int i, int k) const { return slice ? t3.sign3[i] : sign2[i * nn + k]; }
  PairSign s31(int k, int i) const { return slice ? t3.sign3r[i] : sign2[k * nn + i]; }
  std::uint8_t p3(int i, int k) const { return slice ? t3.pair3[i] : pair[i * nn + k]; }
  bool same3(int i, int k) const { return slice ? t3.coincide3[i] != 0 : i == k; }

  // The cross products w_1^s × w_2^t of the cells (i1, i2, ·) when {1,2} is not
  // force-closure (the 3-contact TSPs need them).
  void crosses(int i1, int i2, CrossWithBound (&x)[2][2]) const {
    if (pair[i1 * nn + i2] != 0) return;
    for (int s = 0; s < 2; ++s)
      for (int t = 0; t < 2; ++t) x[s][t] = cross_with_bound(grid.edge(i1, s), grid.edge(i2, t));
  }

  // The value of cell (i1, i2, i3), i1 ≠ i2, given crosses(i1, i2, x).
  std::uint8_t operator()(int i1, int i2, int i3, const CrossWithBound (&x)[2][2]) const {
    FINGERGAIT_ASSERT(i1 != i2 && i1 >= 0 && i2 >= 0 && static_cast<std::size_t>(i1) < nn &&
                      static_cast<std::size_t>(i2) < nn);
    FINGERGAIT_ASSERT(i3 >= 0 && (slice ? i3 == 0 : static_cast<std::size_t>(i3) < nn));
    if (same3(i1, i3) || same3(i2, i3)) return 0;
    const bool fc12 = pair[i1 * nn + i2] != 0;
    std::uint8_t v = (fc12 ? kPair12 : 0) | (p3(i1, i3) ? kPair13 : 0) | (p3(i2, i3) ? kPair23 : 0);
    const PairSign a12 = sign2[i1 * nn + i2], a21 = sign2[i2 * nn + i1];
    const PairSign a13 = s13(i1, i3), a31 = s31(i3, i1);
    const PairSign a23 = s13(i2, i3), a32 = s31(i3, i2);
    // The plane of one contact's friction sector supports the other two contacts'
    // wrenches: faces (v0,v1), (v2,v3), (v4,v5) of Definition 3.1, decided by the
    // 2-contact tables alone.
    if (v != 0 || own_plane_supports(a12, a13) || own_plane_supports(a21, a23) ||
        own_plane_supports(a31, a32))
      return v;
    // FC-3 test on (w_1^±, w_2^±, w_3^±): twelve 2-contact signs from the tables,
    // eight 3-contact signs computed here.
    std::uint32_t pos = 0, neg = 0;
    auto put = [&](int t, int sgn) {
      if (sgn > 0) pos |= 1u << t;
      if (sgn < 0) neg |= 1u << t;
    };
    // det[v0 v1 v_k]: contact 1's own pair against contacts 2 and 3.
    put(faces.index(0, 1, 2), a12.a);
    put(faces.index(0, 1, 3), a12.b);
    put(faces.index(0, 1, 4), a13.a);
    put(faces.index(0, 1, 5), a13.b);
    // det[v_k v2 v3] = det[v2 v3 v_k] (cyclic) for k = 0, 1; det[v2 v3 v_k], k = 4, 5.
    put(faces.index(0, 2, 3), a21.a);
    put(faces.index(1, 2, 3), a21.b);
    put(faces.index(2, 3, 4), a23.a);
    put(faces.index(2, 3, 5), a23.b);
    // det[v_k v4 v5] = det[v4 v5 v_k] for k = 0 … 3.
    put(faces.index(0, 4, 5), a31.a);
    put(faces.index(1, 4, 5), a31.b);
    put(faces.index(2, 4, 5), a32.a);
    put(faces.index(3, 4, 5), a32.b);
    const int k3 = slice ? 0 : i3;
    for (int s = 0; s < 2; ++s)
      for (int t = 0; t < 2; ++t)
        for (int r = 0; r < 2; ++r)
          put(faces.index(s, 2 + t, 4 + r),
              exact_tsp(x[s][t], grid.edge(i1, s), grid.edge(i2, t), c3.edge(k3, r), in_range));
    int fc = faces.force_closure(pos, neg);
    if (fc < 0) {
      const Wrench w[6] = {grid.plus[i1],  grid.minus[i1], grid.plus[i2],
                           grid.minus[i2], c3.edge(k3, 0), c3.edge(k3, 1)};
      fc = force_closure_def31(w);
    }
    return fc > 0 ? kTriple : 0;
  }
};

// The cells of a slice at u3: (i1, i2) for i1 ≠ i2.
void fill_slice(Atlas& atlas, const TripleCell& cell, int n, int threads,
                const ProgressFn& progress) {
  const auto nn = static_cast<std::size_t>(n);
  FINGERGAIT_DEMAND(cell.slice && atlas.cells.size() == nn * nn);
  parallel_rows(n, threads, progress, [&](int i1) {
    for (int i2 = 0; i2 < n; ++i2) {
      if (i1 == i2) continue;
      CrossWithBound x[2][2];
      cell.crosses(i1, i2, x);
      atlas.cells[static_cast<std::size_t>(i1) * nn + i2] = cell(i1, i2, 0, x);
    }
  });
}

// The cells of the volume: each cell i1 < i2 < i3 once; its five permutations take its value
// with the pair bits relabelled (a pair's verdict and Definition 3.1's do not depend on the
// order of the contacts, and every sign is exact), and cells of coinciding contacts stay 0.
// Each thread writes the cells of its own triples, so no byte is written twice.
void fill_volume(Atlas& atlas, const TripleCell& cell, int n, int threads,
                 const ProgressFn& progress) {
  const auto nn = static_cast<std::size_t>(n);
  FINGERGAIT_DEMAND(!cell.slice && atlas.cells.size() == nn * nn * nn);
  std::uint8_t* cells = atlas.cells.data();
  auto at = [&](int a, int b, int c) -> std::uint8_t& {
    return cells[(static_cast<std::size_t>(a) * nn + b) * nn + c];
  };
  // One work item a block of kBlock values of i2 for one i1 (the u3 lines of their cells,
  // i2 > i1), so that Ctrl-C is heard within some 16,000 cells at 1024³ (a row of i1 alone
  // was up to half a million cells, 0.1 s, each written six times over the volume), and
  // the two threads write the bytes of neighbouring i2 (at(i3, i1, i2)) in blocks of their
  // own, not in the same cache lines.
  constexpr int kBlock = 16;
  const int blocks = (n + kBlock - 1) / kBlock;
  parallel_rows(n * blocks, threads, progress, [&](int item) {
    const int i1 = item / blocks;
    const int first = (item % blocks) * kBlock;
    for (int i2 = std::max(first, i1 + 1); i2 < std::min(first + kBlock, n); ++i2) {
      CrossWithBound x[2][2];
      cell.crosses(i1, i2, x);
      for (int i3 = i2 + 1; i3 < n; ++i3) {
        const std::uint8_t v = cell(i1, i2, i3, x);
        FINGERGAIT_ASSERT((v & ~(kTriple | kPair12 | kPair13 | kPair23)) == 0);
        const std::uint8_t t = v & kTriple;
        const std::uint8_t b12 = v & kPair12, b13 = (v & kPair13) >> 1, b23 = (v & kPair23) >> 2;
        // The value of a permuted cell: its {1,2}, {1,3}, {2,3} bits from these.
        auto bits = [t](int p12, int p13, int p23) {
          return static_cast<std::uint8_t>(t | p12 | p13 << 1 | p23 << 2);
        };
        at(i1, i2, i3) = v;
        at(i1, i3, i2) = bits(b13, b12, b23);
        at(i2, i1, i3) = bits(b12, b23, b13);
        at(i2, i3, i1) = bits(b23, b12, b13);
        at(i3, i1, i2) = bits(b13, b23, b12);
        at(i3, i2, i1) = bits(b23, b13, b12);
      }
    }
  });
}

// Counts over all cells, from how often each value occurs.
AtlasCounts count_cells(const std::vector<std::uint8_t>& cells) {
  AtlasCounts c;
  c.cells = cells.size();
  std::array<std::uint64_t, 256> seen{};
  for (const std::uint8_t v : cells) ++seen[v];
  for (unsigned v = 1; v < seen.size(); ++v) {
    c.force_closure += seen[v];
    for (int b = 0; b < 4; ++b) c.by_bit[b] += ((v >> b) & 1) * seen[v];
    if (std::popcount(v & 7u) >= 2) c.gait_transition += seen[v];
  }
  FINGERGAIT_DEMAND(c.force_closure <= c.cells && c.gait_transition <= c.force_closure);
  return c;
}

// cells: `size` zeros, made 4 MiB at a time with `progress` asked between the blocks (a
// block is some 5-10 ms of page faults here).
void zeroed_cells(std::vector<std::uint8_t>& cells, std::size_t size, const ProgressFn& progress) {
  constexpr std::size_t kBlock = std::size_t{4} << 20;
  cells.clear();
  cells.reserve(size);
  while (cells.size() < size) {
    cells.resize(std::min(size, cells.size() + kBlock));
    if (progress) progress(0.0);
  }
}

}  // namespace

Atlas compute_atlas(const Curve& curve, double mu, const AtlasRequest& req,
                    const ProgressFn& progress) {
  check_atlas_request(mu, req);
  const int n = req.res;
  const int threads = req.threads > 0
                          ? req.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  Contacts grid;
  for (int i = 0; i < n; ++i) grid.add(curve, atlas_cell_u(i, n), mu);
  FINGERGAIT_DEMAND(grid.plus.size() == static_cast<std::size_t>(n) &&
                    grid.minus.size() == grid.plus.size() && grid.own.size() == grid.plus.size());

  // A(i,j), B(i,j) for every ordered pair of grid values, and the pair verdicts.
  const auto nn = static_cast<std::size_t>(n);
  std::vector<PairSign> sign2(nn * nn);
  parallel_rows(n, threads, {}, [&](int i) {
    for (int j = 0; j < n; ++j) sign2[i * nn + j] = pair_sign(grid, i, grid, j);
  });
  std::vector<std::uint8_t> pair(nn * nn);
  for (std::size_t i = 0; i < nn; ++i)
    for (std::size_t j = 0; j < nn; ++j)
      pair[i * nn + j] = i != j && pair_fc(sign2[i * nn + j], sign2[j * nn + i]);

  Atlas atlas;
  if (req.fingers == 2) {
    atlas.shape = {nn, nn};
    atlas.cells = std::move(pair);
  } else {
    // The third contact: either the grid again or the single slice value.
    Contacts third;
    const bool slice = req.slice_u3.has_value();
    if (slice) third.add(curve, *req.slice_u3, mu);
    const SliceTables t3(grid, slice ? &third : nullptr, nn);
    const TripleCell cell{.grid = grid,
                          .c3 = slice ? third : grid,
                          .sign2 = sign2,
                          .pair = pair,
                          .t3 = t3,
                          .slice = slice,
                          .nn = nn};
    atlas.shape = slice ? std::vector<std::size_t>{nn, nn} : std::vector<std::size_t>{nn, nn, nn};
    zeroed_cells(atlas.cells, nn * nn * (slice ? 1 : nn), progress);
    if (slice) {
      fill_slice(atlas, cell, n, threads, progress);
    } else {
      fill_volume(atlas, cell, n, threads, progress);
    }
  }
  atlas.counts = count_cells(atlas.cells);
  return atlas;
}

}  // namespace fingergait
