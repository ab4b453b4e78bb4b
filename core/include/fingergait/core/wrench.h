// Edge wrenches and the grasp map (section 2, eq. 2.1–2.3).
//
// A point contact with Coulomb friction μ at p(u) has the friction sector spanned by the
// edge forces f± = n(u) ± μ t(u) (normal component 1). Their wrenches, with moments about
// the origin of the object frame O, are the edge wrenches
//   w± = [f±; p(u) ⊗ f±].
// The grasp map of an n-contact grasp q = (u_1, …, u_n) is the 3 × 2n matrix
//   W(q) = [w_1^+  w_1^-  …  w_n^+  w_n^-]                                       (2.3)
// so column 2i is w_{i+1}^+ and column 2i+1 is w_{i+1}^- (0-based), i.e. the paper's
// w_{2i−1} and w_{2i} for contact i counted from 1.
#pragma once

#include <span>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/types.h"

namespace fingergait {

struct EdgeWrenches {
  Wrench plus;
  Wrench minus;
};

// w± at the contact point p with unit tangent t and inward normal n, all in O.
EdgeWrenches edge_wrenches(const Vec2& p, const Vec2& t, const Vec2& n, double mu);
// w± at p(u) on the curve.
EdgeWrenches edge_wrenches(const Curve& curve, double u, double mu);

// The columns of W(q), eq. 2.3, in the order w_1^+, w_1^-, …, w_n^+, w_n^-.
std::vector<Wrench> grasp_map(const Curve& curve, std::span<const double> q, double mu);

}  // namespace fingergait
