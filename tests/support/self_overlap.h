// An independent test of whether a planar 3R finger overlaps itself, from the finger's raw
// numbers (no fingergait code): its tip disk against its own links 1 and 2, and its link 1
// against its link 3, the pairs sim/interference.h checks with hand.self_interference; and
// its adjacent links against each other beyond their knuckle, each rectangle shortened by
// k = (w/2) / tan(15°) at the shared joint, which is what the fold limit of ±150° (sim/model.h)
// keeps apart: the shortened rectangles touch at a bend of exactly 150°. A link no longer than
// k is not checked against its neighbour.
//
// Geometry (sim/model.h's): link j is the rectangle of `width` centred on the segment from
// joint j to joint j + 1, joint 1 at the base, link j along φ_j = θ_B + q_1 + … + q_j; the
// tip is the disk of radius r centred at the distal end of link 3. A disk overlaps a
// rectangle when the distance from its centre to the rectangle (closed form in the
// rectangle's frame) is below r − tol; two rectangles overlap when no axis of either
// separates them by more than −tol (the separating axis theorem).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace fingergait::test_support {

struct RawFinger {
  std::array<double, 3> base{};   // x, y, θ (rad)
  std::array<double, 3> links{};  // l_1, l_2, l_3
  double width = 0.2;
  double tip_radius = 0.7;
};

// The pairs of finger `f` at joints q that overlap by more than tol: "tip/link 1",
// "tip/link 2", "link 1/link 3", "link 1/link 2", "link 2/link 3"; empty when it is clear of
// itself.
std::vector<std::string> self_overlaps(const RawFinger& f, const std::array<double, 3>& q,
                                       double tol = 1e-9);

}  // namespace fingergait::test_support
