#include "fingergait/core/grasp_modes.h"

#include <algorithm>
#include <bit>
#include <cassert>

#include "fingergait/core/force_closure.h"

namespace fingergait {
namespace {

// The next larger mask with the same number of bits set (Gosper's hack).
ContactMask next_combination(ContactMask x) {
  const ContactMask lowest = x & (~x + 1);
  const ContactMask ripple = x + lowest;
  return ripple | (((x ^ ripple) >> 2) / lowest);
}

}  // namespace

bool subset_force_closure(std::span<const Wrench> grasp_map, ContactMask mask) {
  Wrench columns[2 * kMaxContacts];
  std::size_t m = 0;
  for (ContactMask rest = mask; rest != 0; rest &= rest - 1) {
    const auto i = static_cast<std::size_t>(std::countr_zero(rest));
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
  const int n = static_cast<int>(grasp_map.size() / 2);
  assert(n >= 2 && n <= kMaxContacts && grasp_map.size() % 2 == 0);
  std::vector<ContactMask> modes;
  if (!force_closure(grasp_map)) return modes;
  // Subsets by increasing size k, skipping supersets of modes found (FCGRASPID, lines
  // 4–13); by Proposition 5.2 no mode has more than 6 contacts.
  const int k_max = std::min(n, kSteinitzBound);
  for (int k = 2; k <= k_max; ++k) {
    const std::size_t found_before = modes.size();
    const ContactMask first = (ContactMask{1} << k) - 1;
    const ContactMask last = first << (n - k);
    for (ContactMask s = first;; s = next_combination(s)) {
      bool contains_mode = false;
      for (std::size_t f = 0; f < found_before && !contains_mode; ++f)
        contains_mode = (s & modes[f]) == modes[f];
      if (!contains_mode && subset_force_closure(grasp_map, s)) modes.push_back(s);
      if (s == last) break;
    }
  }
  // Sorted as contact lists, lexicographically.
  std::sort(modes.begin(), modes.end(), [](ContactMask x, ContactMask y) {
    return contacts_of(x) < contacts_of(y);
  });
  return modes;
}

}  // namespace fingergait
