// Tests core/src/atlas.cpp: every cell against the direct per-grasp computation, the
// disk's analytic FC-2 sets (eq. 6.1–6.3), slices against the volume, and bad requests.
#include "fingergait/core/atlas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>

#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/wrench.h"
#include "support/lp_force_closure.h"

namespace fingergait {
namespace {

AtlasRequest request(int fingers, int res, std::optional<double> slice = {}, int threads = 0) {
  AtlasRequest r;
  r.fingers = fingers;
  r.res = res;
  r.slice_u3 = slice;
  r.threads = threads;
  return r;
}

// The value of one 3-finger cell from FCGRASPID directly.
std::uint8_t direct_value(const Curve& curve, double mu, const std::vector<double>& q) {
  const std::vector<Wrench> w = grasp_map(curve, q, mu);
  std::uint8_t v = 0;
  for (const ContactMask m : fc_grasp_id(w)) {
    if (m == 0b011) v |= kPair12;
    if (m == 0b101) v |= kPair13;
    if (m == 0b110) v |= kPair23;
    if (m == 0b111) v |= kTriple;
  }
  return v;
}

TEST(Atlas, TwoFingersMatchDirectTest) {
  for (const auto& curve : {make_ellipse(4, 2.5), make_superellipse(3, 2, 6)}) {
    const int n = 97;
    const Atlas a = compute_atlas(*curve, 0.3, request(2, n));
    ASSERT_EQ(a.shape, (std::vector<std::size_t>{97, 97}));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const std::vector<double> q{atlas_cell_u(i, n), atlas_cell_u(j, n)};
        const bool fc = i != j && force_closure(grasp_map(*curve, q, 0.3));
        ASSERT_EQ(a.cells[static_cast<std::size_t>(i * n + j)], fc) << i << "," << j;
      }
  }
}

TEST(Atlas, ThreeFingersMatchFcGraspId) {
  const auto curve = make_ellipse(4, 2.5);
  const int n = 24;
  const Atlas a = compute_atlas(*curve, 0.3, request(3, n, std::nullopt, 2));
  ASSERT_EQ(a.cells.size(), static_cast<std::size_t>(n * n * n));
  std::uint64_t triple = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const std::uint8_t v = a.cells[static_cast<std::size_t>((i * n + j) * n + k)];
        const bool coincide = i == j || j == k || i == k;
        const std::uint8_t expected =
            coincide ? 0
                     : direct_value(*curve, 0.3,
                                    {atlas_cell_u(i, n), atlas_cell_u(j, n), atlas_cell_u(k, n)});
        ASSERT_EQ(v, expected) << i << "," << j << "," << k;
        triple += v == kTriple;
      }
  EXPECT_GT(triple, 0u);
  EXPECT_GT(a.counts.gait_transition, 0u);
  EXPECT_EQ(a.counts.by_bit[3], triple);
}

TEST(Atlas, DiskFc2SetsAreTheAnalyticStrips) {
  // Fingers i, j on a disk are force-closure iff their angular distance exceeds
  // 2 tan⁻¹(1/μ) (the strips between the planes 6.1–6.3); FC-3 cells checked by LP.
  const auto disk = make_circle(1.0);
  const double mu = 0.3;
  const double crit = 2.0 * std::atan(1.0 / mu);
  const int n = 64;
  const Atlas a = compute_atlas(*disk, mu, request(3, n));
  auto strip = [&](int i, int j) {
    return std::fabs(std::remainder(atlas_cell_u(i, n) - atlas_cell_u(j, n), kTwoPi)) > crit;
  };
  int triples = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        if (i == j || j == k || i == k) continue;
        const std::uint8_t v = a.cells[static_cast<std::size_t>((i * n + j) * n + k)];
        const std::uint8_t pairs =
            (strip(i, j) ? kPair12 : 0) | (strip(i, k) ? kPair13 : 0) | (strip(j, k) ? kPair23 : 0);
        ASSERT_EQ(v & 7, pairs) << i << "," << j << "," << k;
        if (pairs == 0) {
          const std::vector<double> q{atlas_cell_u(i, n), atlas_cell_u(j, n), atlas_cell_u(k, n)};
          const bool lp = test_support::lp_force_closure(grasp_map(*disk, q, mu));
          ASSERT_EQ(v == kTriple, lp) << i << "," << j << "," << k;
          triples += lp;
        }
      }
  EXPECT_GT(triples, 0) << "regions (4) and (5) of Fig. 4";
}

TEST(Atlas, SliceEqualsVolumeAtCellCentre) {
  const auto curve = make_ellipse(4, 2.5);
  const int n = 40;
  const Atlas vol = compute_atlas(*curve, 0.3, request(3, n));
  for (const int k : {0, 7, 23}) {
    const Atlas s = compute_atlas(*curve, 0.3, request(3, n, atlas_cell_u(k, n)));
    ASSERT_EQ(s.shape, (std::vector<std::size_t>{40, 40}));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        ASSERT_EQ(s.cells[static_cast<std::size_t>(i * n + j)],
                  vol.cells[static_cast<std::size_t>((i * n + j) * n + k)]);
  }
}

TEST(Atlas, ThreadCountDoesNotChangeTheResult) {
  const auto curve = make_superellipse(3, 2, 4);
  const Atlas one = compute_atlas(*curve, 0.5, request(3, 48, std::nullopt, 1));
  const Atlas two = compute_atlas(*curve, 0.5, request(3, 48, std::nullopt, 3));
  EXPECT_EQ(one.cells, two.cells);
}

TEST(Atlas, BadRequestsAreRefused) {
  const auto curve = make_ellipse(4, 2.5);
  EXPECT_THROW(compute_atlas(*curve, 0.3, request(4, 8)), InputError);
  EXPECT_THROW(compute_atlas(*curve, 0.3, request(2, 1)), InputError);
  EXPECT_THROW(compute_atlas(*curve, 0.3, request(3, 5000)), InputError);
  EXPECT_THROW(compute_atlas(*curve, -0.3, request(2, 8)), InputError);
  EXPECT_THROW(compute_atlas(*curve, 0.3, request(2, 8, 1.0)), InputError);
  EXPECT_THROW(compute_atlas(*curve, 0.3, request(3, 8, NAN)), InputError);
}

}  // namespace
}  // namespace fingergait
