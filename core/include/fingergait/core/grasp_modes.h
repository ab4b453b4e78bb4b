// Force-closure contact modes: FCGRASPID (section 5).
//
// An FC-k contact mode of an n-contact grasp is a set of k contacts that is force-closure
// while no proper subset of it is: a minimal force-closure subset. FCGRASPID lists them
// all by increasing size, skipping supersets of modes already found. By Steinitz's
// theorem (Proposition 5.2) every mode has at most 6 contacts, so sizes above 6 are never
// examined: the cost is Σ_{k=2}^{min(n,6)} C(n, k) force-closure tests at most.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "fingergait/core/types.h"

namespace fingergait {

// A set of contacts as a bit mask: bit i set ⇔ contact i (0-based) is in the set.
using ContactMask = std::uint64_t;

inline constexpr int kMaxContacts = 64;
inline constexpr int kSteinitzBound = 6;  // Proposition 5.2

// Force closure of the contacts in `mask`, given the grasp map W (two columns a contact).
bool subset_force_closure(std::span<const Wrench> grasp_map, ContactMask mask);

// FCGRASPID: all minimal force-closure subsets, sorted lexicographically as ascending
// contact lists. Empty when the whole grasp is not force-closure.
// n = grasp_map.size() / 2, 2 ≤ n ≤ 64.
std::vector<ContactMask> fc_grasp_id(std::span<const Wrench> grasp_map);
// fc_grasp_id of a grasp map the caller has found force-closure (force_closure(grasp_map)
// true), without testing it again: the same modes (fg.fc_batch's rows).
std::vector<ContactMask> fc_grasp_id_of_force_closure(std::span<const Wrench> grasp_map);

// The contacts of a mask, ascending, 0-based.
std::vector<int> contacts_of(ContactMask mask);

// Checks the contact parameters of a grasp (`fingergait fc --contacts`, the Python fc):
// 2 … kMaxContacts of them, each finite and at most 1e6 in magnitude, pairwise distinct on
// the circle S¹ (closer than 1e-9 mod 2π is the same contact). Throws InputError naming
// `what`: "--contacts: contacts 1 and 3 coincide (u = 0 and 6.283185307179586)".
void check_contacts(std::span<const double> u, std::string_view what);

}  // namespace fingergait
