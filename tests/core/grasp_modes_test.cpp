// Tests core/src/grasp_modes.cpp: FCGRASPID against brute force over all subsets, and the
// Steinitz bound of Proposition 5.2.
#include "fingergait/core/grasp_modes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <map>

#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

std::vector<Wrench> columns_of(const std::vector<Wrench>& w, ContactMask mask) {
  std::vector<Wrench> out;
  for (int i : contacts_of(mask)) {
    out.push_back(w[2 * static_cast<std::size_t>(i)]);
    out.push_back(w[2 * static_cast<std::size_t>(i) + 1]);
  }
  return out;
}

// All minimal force-closure subsets by brute force over every subset, with the LP test.
std::vector<ContactMask> brute_force_modes(const std::vector<Wrench>& w) {
  const int n = static_cast<int>(w.size() / 2);
  const ContactMask full = (ContactMask{1} << n) - 1;
  std::vector<char> fc(full + 1, 0);
  for (ContactMask s = 1; s <= full; ++s)
    fc[s] = std::popcount(s) >= 2 && test_support::lp_force_closure(columns_of(w, s));
  std::vector<ContactMask> modes;
  for (ContactMask s = 1; s <= full; ++s) {
    if (!fc[s]) continue;
    bool minimal = true;
    for (ContactMask rest = s; rest && minimal; rest &= rest - 1)
      minimal = !fc[s & ~(rest & (~rest + 1))];
    if (minimal) modes.push_back(s);
  }
  std::sort(modes.begin(), modes.end(),
            [](ContactMask a, ContactMask b) { return contacts_of(a) < contacts_of(b); });
  return modes;
}

TEST(GraspModes, MatchesBruteForceAndSteinitzBound) {
  test_support::Rng rng(31);
  const auto curve = make_ellipse(4, 2.5);
  const double mus[] = {0.02, 0.1, 0.3};
  std::map<int, int> sizes;
  int fc_grasps = 0;
  for (int trial = 0; trial < 240; ++trial) {
    const int n = 3 + trial % 10;  // 3 … 12
    const double mu = mus[trial % 3];
    const auto q = test_support::random_contacts(rng, n, 0.02);
    const std::vector<Wrench> w = grasp_map(*curve, q, mu);
    const std::vector<ContactMask> modes = fc_grasp_id(w);
    ASSERT_EQ(modes, brute_force_modes(w)) << "trial " << trial;
    ASSERT_EQ(modes.empty(), !force_closure(w));
    if (!modes.empty()) {
      ASSERT_EQ(fc_grasp_id_of_force_closure(w), modes) << "trial " << trial;
    }
    fc_grasps += !modes.empty();
    for (const ContactMask m : modes) {
      const int k = std::popcount(m);
      ASSERT_LE(k, kSteinitzBound) << "Proposition 5.2";
      ++sizes[k];
      // Minimal: force-closure, and no longer so with any one contact lifted.
      ASSERT_TRUE(subset_force_closure(w, m));
      for (const int i : contacts_of(m))
        ASSERT_FALSE(subset_force_closure(w, m & ~(ContactMask{1} << i)));
    }
  }
  EXPECT_GT(fc_grasps, 150);
  EXPECT_GT(sizes[2], 0);
  EXPECT_GT(sizes[3], 0);
  EXPECT_GT(sizes[4], 0);  // small μ needs four or more contacts
}

TEST(GraspModes, ThreeContactsHaveOnlyFc2OrFc3Modes) {
  test_support::Rng rng(32);
  const auto curve = make_ellipse(4, 2.5);
  for (int trial = 0; trial < 2000; ++trial) {
    const auto q = test_support::random_contacts(rng, 3, 0.05);
    const std::vector<ContactMask> modes = fc_grasp_id(grasp_map(*curve, q, 0.3));
    const bool triple = std::find(modes.begin(), modes.end(), ContactMask{7}) != modes.end();
    if (triple) {
      ASSERT_EQ(modes.size(), 1u) << "an FC-3 mode excludes FC-2 modes";
    }
    for (const ContactMask m : modes) ASSERT_TRUE(std::popcount(m) == 2 || m == 7);
  }
}

TEST(GraspModes, SortedContactLists) {
  // A 4-contact grasp of the ellipse with FC-2 modes {1,3}, {2,4} (antipodal pairs).
  const auto curve = make_ellipse(4, 2.5);
  const std::vector<double> q{0.0, 1.5707963, 3.1415926, 4.712389};
  const std::vector<ContactMask> modes = fc_grasp_id(grasp_map(*curve, q, 0.3));
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_EQ(contacts_of(modes[0]), (std::vector<int>{0, 2}));
  EXPECT_EQ(contacts_of(modes[1]), (std::vector<int>{1, 3}));
}

}  // namespace
}  // namespace fingergait
