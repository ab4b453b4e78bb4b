#include "fingergait/core/grasp_modes.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/io.h"

namespace fingergait {
bool subset_force_closure(std::span<const Wrench> grasp_map, ContactMask mask) {
  Wrench columns[2 * kMaxContacts];
  std::size_t m = 0;
  for (ContactMask rest = mask; rest != 0; rest &= rest - 1) {
    const auto i = static_cast<std::size_t>(std::countr_zero(rest));
    FINGERGAIT_ASSERT(2 * i + 1 < grasp_map.size());
    columns[m++] = grasp_map[2 * i];
    columns[m++] = grasp_map[2 * i + 1];
  }
  return force_closure(std::span<const Wrench>(columns, m));
}

std::vector<int> contacts_of(ContactMask mask) {
  std::vector<int> out;
  for (ContactMask rest = mask; rest != 0; rest &= rest - 1) out.push_back(std::countr_zero(rest));
  return out;
}

std::vector<ContactMask> fc_grasp_id(std::span<const Wrench> grasp_map) {
  if (!force_closure(grasp_map)) return {};
  return fc_grasp_id_of_force_closure(grasp_map);
}

std::vector<ContactMask> fc_grasp_id_of_force_closure(std::span<const Wrench> grasp_map) {
  const int n = static_cast<int>(grasp_map.size() / 2);
  FINGERGAIT_ASSERT(n >= 2 && n <= kMaxContacts && grasp_map.size() % 2 == 0);
  std::vector<ContactMask> modes;
  // FCGRASPID (lines 4–13) by increasing size k, level by level. Force closure is kept by
  // adding contacts, so a k-set contains a mode of fewer contacts exactly when one of its
  // (k − 1)-subsets is force-closure, and a set that is not force-closure (open) has only
  // open subsets. Every open k-set and every mode is therefore made once, from the open
  // set of its k − 1 lowest contacts and one contact above them. A candidate that contains
  // a mode is skipped untested; the others are tested, and are modes or open sets of the
  // next size. Whether a candidate contains a mode is asked of the modes themselves while
  // they are few (one mask test each), else of its k − 1 other (k − 1)-subsets, each
  // looked up among the open sets. By Proposition 5.2 no mode has more than 6 contacts.
  // The whole grasp is force-closure: a candidate of all n contacts is a mode untested.
  const ContactMask all = n == kMaxContacts ? ~ContactMask{0} : (ContactMask{1} << n) - 1;
  constexpr std::size_t kScanPerLookup = 16;
  const int k_max = std::min(n, kSteinitzBound);
  std::vector<ContactMask> open;  // the open sets of the current size, ascending
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const ContactMask s = (ContactMask{1} << i) | (ContactMask{1} << j);
      if (s == all || subset_force_closure(grasp_map, s))
        modes.push_back(s);
      else
        open.push_back(s);
    }
  for (int k = 3; k <= k_max && !open.empty(); ++k) {
    std::sort(open.begin(), open.end());
    const std::size_t modes_before = modes.size();  // those of fewer than k contacts
    // A mask test is far cheaper than a look-up (a binary search that misses the cache).
    const bool scan = modes_before <= kScanPerLookup * static_cast<std::size_t>(k - 2) *
                                          static_cast<std::size_t>(std::bit_width(open.size()));
    std::vector<ContactMask> next;
    for (const ContactMask s : open) {
      for (int e = std::bit_width(s); e < n; ++e) {
        const ContactMask c = s | (ContactMask{1} << e);
        bool contains_mode = false;
        if (scan) {
          for (std::size_t f = 0; f < modes_before && !contains_mode; ++f)
            contains_mode = (c & modes[f]) == modes[f];
        } else {
          // The subsets without one of s's contacts (s itself is open).
          for (ContactMask rest = s; rest != 0 && !contains_mode; rest &= rest - 1)
            contains_mode =
                !std::binary_search(open.begin(), open.end(), c & ~(rest & (~rest + 1)));
        }
        if (contains_mode) continue;
        if (c == all || subset_force_closure(grasp_map, c))
          modes.push_back(c);
        else if (k < k_max)
          next.push_back(c);
      }
    }
    open = std::move(next);
  }
  for (const ContactMask s : modes)
    FINGERGAIT_DEMAND((s & ~all) == 0 && std::popcount(s) >= 2 && std::popcount(s) <= k_max);
  // Sorted as contact lists, lexicographically.
  std::sort(modes.begin(), modes.end(),
            [](ContactMask x, ContactMask y) { return contacts_of(x) < contacts_of(y); });
  return modes;
}

void check_contacts(std::span<const double> u, std::string_view what) {
  const std::string name(what);
  if (u.size() < 2)
    throw InputError(name + ": need at least two contacts, got " + std::to_string(u.size()));
  if (u.size() > static_cast<std::size_t>(kMaxContacts))
    throw InputError(name + ": at most " + std::to_string(kMaxContacts) + " contacts");
  for (std::size_t i = 0; i < u.size(); ++i)
    if (!std::isfinite(u[i]) || std::fabs(u[i]) > 1e6)
      throw InputError(name + ": contact " + std::to_string(i + 1) +
                       " must be finite and at most 1e6 in magnitude, got " + format_double(u[i]));
  for (std::size_t i = 0; i < u.size(); ++i)
    for (std::size_t j = i + 1; j < u.size(); ++j)
      if (std::fabs(std::remainder(u[i] - u[j], kTwoPi)) < 1e-9)
        throw InputError(name + ": contacts " + std::to_string(i + 1) + " and " +
                         std::to_string(j + 1) + " coincide (u = " + format_double(u[i]) + " and " +
                         format_double(u[j]) + ")");
}

}  // namespace fingergait
