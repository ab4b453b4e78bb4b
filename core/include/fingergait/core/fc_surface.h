// FC-surfaces of the n-contact C-space (section 4).
//
// An FC-surface is the zero set in C_n of one triple scalar product of edge wrenches,
// (w_a × w_b) · w_c = 0. By the cyclic property each unordered triple of columns of W(q)
// gives one surface, C(2n, 3) in all, and every one is a permutation of six base
// equations (contacts i, j, k; w_i^± are the edge wrenches at u_i):
//   (4.1)  [w_i^+ × w_i^-] · w_j^+        (4.5)  [w_i^+ × w_j^+] · w_k^+
//   (4.2)  [w_i^+ × w_i^-] · w_j^-        (4.6)  [w_i^+ × w_j^+] · w_k^-
//                                         (4.8)  [w_i^+ × w_j^-] · w_k^-
//                                         (4.12) [w_i^- × w_j^-] · w_k^-
// 2-contact surfaces (two wrenches of one contact): 4·C(n, 2) of them, from 4.1 and 4.2
// (4.3 and 4.4 are 4.1 and 4.2 with i and j swapped). 3-contact surfaces: 8·C(n, 3), from
// 4.5, 4.6, 4.8 and 4.12 (4.7, 4.9, 4.10, 4.11 are cyclic rotations of 4.6 and 4.8), so
//   4·C(n, 2) + 8·C(n, 3) = C(2n, 3).
// Every surface below is stated so that its base equation evaluated at its contacts equals
// the TSP of its three columns taken in ascending column order, with sign +1: only cyclic
// rotations, which keep the TSP, are ever needed.
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/wrench.h"

namespace fingergait {

enum class BaseEquation { k4_1, k4_2, k4_5, k4_6, k4_8, k4_12 };

// "4.1", "4.2", "4.5", "4.6", "4.8", "4.12".
std::string_view equation_number(BaseEquation e);

struct FcSurface {
  std::array<int, 3> columns;  // ascending column indices of W(q) (2i: w_i^+, 2i+1: w_i^-)
  BaseEquation base;
  std::array<int, 3> contacts;  // contact indices (0-based) in the base equation's order
                                // i, j[, k]; contacts[2] = −1 for a 2-contact surface
  bool two_contact() const { return contacts[2] < 0; }
};

// The base equation at contacts (u_i, u_j[, u_k]) of the curve; u_k is ignored by 4.1/4.2.
double base_equation(BaseEquation e, const Curve& curve, double mu, double u_i, double u_j,
                     double u_k = 0.0);

// All C(2n, 3) FC-surfaces of C_n, n ≥ 2, ordered by their column triples.
std::vector<FcSurface> fc_surfaces(int n);

// The surface's TSP at the contact configuration q = (u_1, …, u_n): the function whose
// zero set it is. Usable as a root function of an ODE solver or sampled for plots.
double evaluate(const FcSurface& s, const Curve& curve, double mu, std::span<const double> q);
// The same from every contact's edge wrenches, w[i] = edge_wrenches(curve, q[i], mu), equal
// bit for bit: a caller evaluating many surfaces at one q (all C(2n, 3) of them as root
// functions) computes each contact's wrenches once.
double evaluate(const FcSurface& s, std::span<const EdgeWrenches> w);

}  // namespace fingergait
