// The grip force (grip_force.h): the exact cone test for feasibility, then the gauge of
// −w_ext in the Minkowski sum of the contacts' triangles, cell by cell.
#include "fingergait/core/grip_force.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "exact_sign_internal.h"
#include "fingergait/core/error.h"
#include "fingergait/core/exact_sign.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench.h"

namespace fingergait {
namespace {

// Vertices of T_i whose h · v is within this fraction of |h| (|w^+| + |w^-|) of the
// largest are all tried: ties are where a facet has more cells than one.
constexpr double kTie = 1e-9;
// A cell's solution is feasible when every constraint holds to this fraction of z.
constexpr double kFeasible = 1e-10;
// A cell's matrix is singular when |det| falls below this fraction of its columns' norms.
constexpr double kSingular = 1e-13;

using internal::is_zero;
using internal::kAxes;
using internal::parallel_exact;

// The face of T_i = conv{0, w^+, w^-} a cell puts contact i on, and its (a_i, b_i) there in
// terms of z and the cell's edge coordinates s (one per edge, two for the triangle).
enum class Face : std::uint8_t {
  kZero,           // (0, 0)
  kPlus,           // (z, 0)
  kMinus,          // (0, z)
  kEdgeZeroPlus,   // (s, 0),        0 ≤ s ≤ z
  kEdgeZeroMinus,  // (0, s),        0 ≤ s ≤ z
  kEdgePlusMinus,  // (z − s, s),    0 ≤ s ≤ z
  kTriangle,       // (s_1, s_2),    s_1, s_2 ≥ 0, s_1 + s_2 ≤ z
};
constexpr std::array<Face, 3> kEdges = {Face::kEdgeZeroPlus, Face::kEdgeZeroMinus,
                                        Face::kEdgePlusMinus};

struct FixedFace {
  std::size_t contact;
  Face face;
};

// The cells of the gauge problem in D coordinates of W's span (D = rank W): the least
// feasible z over the cells of the faces of P that the normals tried support.
template <int D>
class CellSearch {
 public:
  using V = Eigen::Matrix<double, D, 1>;
  using M = Eigen::Matrix<double, D, D>;

  CellSearch(std::vector<V> plus, std::vector<V> minus, const V& y)
      : plus_(std::move(plus)),
        minus_(std::move(minus)),
        y_(y),
        m_(plus_.size()),
        size_(m_),
        faces_(m_),
        slot_(m_),
        fixed_(m_),
        options_(m_),
        count_(m_),
        pick_(m_),
        x_(2 * m_) {
    FINGERGAIT_DEMAND(minus_.size() == m_);
    for (std::size_t i = 0; i < m_; ++i) {
      edges_.push_back({plus_[i], minus_[i], minus_[i] - plus_[i]});
      size_[i] = plus_[i].norm() + minus_[i].norm();
    }
  }

  // The direction of edge e of T_i, in kEdges order: w^+, w^-, w^- − w^+.
  const V& edge(std::size_t i, std::size_t e) const { return edges_[i][e]; }
  const V& plus(std::size_t i) const { return plus_[i]; }
  const V& minus(std::size_t i) const { return minus_[i]; }

  // The cells of the faces of P that h and −h support, with the contacts in `fixed` on the
  // given faces (which must be faces the normal maximises) and every other contact on each
  // vertex of its T_i that the normal maximises.
  void try_normal(const V& h, std::span<const FixedFace> fixed) {
    try_oriented(h, fixed);
    try_oriented(-h, fixed);
  }

  // x of the least feasible z; of the least infeasible cell if no cell was feasible; none
  // if no cell could be solved.
  std::optional<std::vector<double>> result() const {
    if (!best_x_.empty()) return best_x_;
    if (!least_violation_x_.empty()) return least_violation_x_;
    return std::nullopt;
  }

 private:
  void try_oriented(const V& h, std::span<const FixedFace> fixed) {
    if (!(h.dot(y_) > 0.0)) return;  // y leaves P through a facet with h · y > 0
    const double h_norm = h.norm();
    std::fill(fixed_.begin(), fixed_.end(), 0);
    for (const FixedFace& f : fixed) {
      const std::size_t i = f.contact;
      FINGERGAIT_ASSERT(i < m_);
      const double vp = h.dot(plus_[i]), vm = h.dot(minus_[i]);
      const double top = std::max({0.0, vp, vm}) - kTie * h_norm * size_[i];
      const bool zero_top = 0.0 >= top, plus_top = vp >= top, minus_top = vm >= top;
      const bool maximised = f.face == Face::kEdgeZeroPlus    ? zero_top && plus_top
                             : f.face == Face::kEdgeZeroMinus ? zero_top && minus_top
                             : f.face == Face::kEdgePlusMinus ? plus_top && minus_top
                                                              : true;  // h ⊥ the triangle
      if (!maximised) return;
      faces_[i] = f.face;
      fixed_[i] = 1;
    }
    for (std::size_t i = 0; i < m_; ++i) {
      count_[i] = 0;
      pick_[i] = 0;
      if (fixed_[i]) continue;
      const double vp = h.dot(plus_[i]), vm = h.dot(minus_[i]);
      const double top = std::max({0.0, vp, vm}) - kTie * h_norm * size_[i];
      if (0.0 >= top) options_[i][count_[i]++] = Face::kZero;
      if (vp >= top) options_[i][count_[i]++] = Face::kPlus;
      if (vm >= top) options_[i][count_[i]++] = Face::kMinus;
      FINGERGAIT_ASSERT(count_[i] >= 1);  // the largest of 0, vp, vm is always within the tie
    }
    // Every combination of the free contacts' maximising vertices (one, unless they tie).
    for (;;) {
      for (std::size_t i = 0; i < m_; ++i)
        if (!fixed_[i]) faces_[i] = options_[i][pick_[i]];
      solve_cell();
      std::size_t i = 0;
      for (; i < m_; ++i) {
        if (fixed_[i]) continue;
        if (++pick_[i] < count_[i]) break;
        pick_[i] = 0;
      }
      if (i == m_) return;
    }
  }

  // The cell faces_: z Σ(vertices) + Σ s_k (edge directions) = y, solved for (z, s), kept
  // if feasible and better than the best so far.
  void solve_cell() {
    M a = M::Zero();
    int n = 1;  // column 0 is z's
    for (std::size_t i = 0; i < m_; ++i) {
      switch (faces_[i]) {
        case Face::kZero:
          break;
        case Face::kPlus:
          a.col(0) += plus_[i];
          break;
        case Face::kMinus:
          a.col(0) += minus_[i];
          break;
        case Face::kEdgeZeroPlus:
        case Face::kEdgeZeroMinus:
        case Face::kEdgePlusMinus: {
          if (n + 1 > D) return;
          slot_[i] = n;
          const std::size_t e = faces_[i] == Face::kEdgeZeroPlus    ? 0
                                : faces_[i] == Face::kEdgeZeroMinus ? 1
                                                                    : 2;
          if (e == 2) a.col(0) += plus_[i];  // (a, b) = (z − s, s)
          a.col(n++) = edges_[i][e];
          break;
        }
        case Face::kTriangle:
          if (n + 2 > D) return;
          slot_[i] = n;
          a.col(n++) = plus_[i];
          a.col(n++) = minus_[i];
          break;
      }
    }
    if (n != D) return;
    double volume = 1.0;
    for (int k = 0; k < D; ++k) volume *= a.col(k).norm();
    if (!(std::abs(a.determinant()) > kSingular * volume)) return;
    const V u = a.partialPivLu().solve(y_);
    const double z = u(0);
    if (!(z > 0.0 && z < std::numeric_limits<double>::infinity())) return;
    if (z >= best_z_) return;
    double violation = 0.0;
    for (std::size_t i = 0; i < m_; ++i) {
      double ai = 0.0, bi = 0.0;
      const int s = slot_[i];
      switch (faces_[i]) {
        case Face::kZero:
          break;
        case Face::kPlus:
          ai = z;
          break;
        case Face::kMinus:
          bi = z;
          break;
        case Face::kEdgeZeroPlus:
          FINGERGAIT_ASSERT(s >= 1 && s < D);
          ai = u(s);
          break;
        case Face::kEdgeZeroMinus:
          bi = u(s);
          break;
        case Face::kEdgePlusMinus:
          ai = z - u(s);
          bi = u(s);
          break;
        case Face::kTriangle:
          FINGERGAIT_ASSERT(s >= 1 && s + 1 < D);
          ai = u(s);
          bi = u(s + 1);
          break;
      }
      x_[2 * i] = ai;
      x_[2 * i + 1] = bi;
      violation = std::max({violation, -ai / z, -bi / z, (ai + bi - z) / z});
    }
    if (violation <= kFeasible) {
      best_z_ = z;
      best_x_ = x_;
    } else if (best_x_.empty() && violation < least_violation_) {
      least_violation_ = violation;
      least_violation_x_ = x_;
    }
  }

  std::vector<V> plus_, minus_;
  V y_;
  std::size_t m_;
  std::vector<std::array<V, 3>> edges_;
  std::vector<double> size_;
  // Scratch of the current normal and cell.
  std::vector<Face> faces_;
  std::vector<int> slot_;  // the cell's first unknown of an edge or triangle contact
  std::vector<std::uint8_t> fixed_;
  std::vector<std::array<Face, 3>> options_;
  std::vector<std::uint8_t> count_, pick_;
  std::vector<double> x_;
  double best_z_ = std::numeric_limits<double>::infinity();
  std::vector<double> best_x_;
  double least_violation_ = std::numeric_limits<double>::infinity();
  std::vector<double> least_violation_x_;
};

// Rank 3: a facet of P is spanned by two edges, of one T_i (its triangle) or of two.
std::optional<std::vector<double>> solve_rank3(std::span<const Wrench> w, const Vec3& y) {
  const std::size_t m = w.size() / 2;
  std::vector<Vec3> plus(m), minus(m);
  for (std::size_t i = 0; i < m; ++i) {
    plus[i] = w[2 * i];
    minus[i] = w[2 * i + 1];
  }
  CellSearch<3> search(std::move(plus), std::move(minus), y);
  for (std::size_t i = 0; i < m; ++i) {
    const FixedFace triangle[] = {{i, Face::kTriangle}};
    search.try_normal(search.plus(i).cross(search.minus(i)), triangle);
  }
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t e = 0; e < 3; ++e)
        for (std::size_t f = 0; f < 3; ++f) {
          const FixedFace pair[] = {{i, kEdges[e]}, {j, kEdges[f]}};
          search.try_normal(search.edge(i, e).cross(search.edge(j, f)), pair);
        }
  return search.result();
}

// Rank 2, in the two coordinates other than `drop` (the plane's projection onto them is
// one to one): a facet of P is an edge, h its perpendicular.
std::optional<std::vector<double>> solve_rank2(std::span<const Wrench> w, const Vec3& y, int drop) {
  const auto project = [&](const Vec3& v) {
    return Eigen::Vector2d(v((drop + 1) % 3), v((drop + 2) % 3));
  };
  const std::size_t m = w.size() / 2;
  std::vector<Eigen::Vector2d> plus(m), minus(m);
  for (std::size_t i = 0; i < m; ++i) {
    plus[i] = project(w[2 * i]);
    minus[i] = project(w[2 * i + 1]);
  }
  CellSearch<2> search(std::move(plus), std::move(minus), project(y));
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t e = 0; e < 3; ++e) {
      const Eigen::Vector2d& d = search.edge(i, e);
      const FixedFace edge[] = {{i, kEdges[e]}};
      search.try_normal(Eigen::Vector2d(-d.y(), d.x()), edge);
    }
  return search.result();
}

// Rank 1, in the coordinate `keep`: P is a segment, its facets the two ends.
std::optional<std::vector<double>> solve_rank1(std::span<const Wrench> w, const Vec3& y, int keep) {
  const std::size_t m = w.size() / 2;
  using V1 = Eigen::Matrix<double, 1, 1>;
  std::vector<V1> plus(m), minus(m);
  for (std::size_t i = 0; i < m; ++i) {
    plus[i] = V1(w[2 * i](keep));
    minus[i] = V1(w[2 * i + 1](keep));
  }
  CellSearch<1> search(std::move(plus), std::move(minus), V1(y(keep)));
  search.try_normal(V1(1.0), {});
  return search.result();
}

// −w_ext = y ∈ cone(W) exactly, for W of rank 3: W is force-closure, or every plane through
// two columns with all columns on one side has y on that side too (the cone's facets are
// among those planes, and a point outside a polyhedral cone is strictly beyond a facet).
bool in_cone_rank3(std::span<const Wrench> w, const Vec3& y) {
  if (force_closure(w)) return true;
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t j = i + 1; j < w.size(); ++j) {
      const CrossWithBound ij = cross_with_bound(w[i], w[j]);
      int side = 0;
      bool supporting = true;
      for (std::size_t k = 0; k < w.size() && supporting; ++k) {
        if (k == i || k == j) continue;
        const int s = tsp_sign(ij, w[i], w[j], w[k]);
        if (s == 0) continue;
        if (side == 0) side = s;
        supporting = s == side;
      }
      // side == 0: w_i ∥ w_j (in rank 3 another column is off any plane through them).
      if (supporting && side != 0 && tsp_sign(ij, w[i], w[j], y) == -side) return false;
    }
  return true;
}

// The same in rank 2, within the plane: the orientation of two vectors of the plane is the
// sign of (a × b)_k, k an axis the plane's normal is not perpendicular to; the cone's
// boundary rays are columns.
bool in_cone_rank2(std::span<const Wrench> w, const Vec3& y, int k) {
  const Vec3& e = kAxes[k];
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (is_zero(w[i])) continue;
    int side = 0;
    bool supporting = true;
    for (std::size_t j = 0; j < w.size() && supporting; ++j) {
      const int s = orient3d(w[i], w[j], e);
      if (s == 0) continue;
      if (side == 0) side = s;
      supporting = s == side;
    }
    if (supporting && side != 0 && orient3d(w[i], y, e) == -side) return false;
  }
  return true;
}

// x for y = −w_ext ≠ 0, or none when y is not in cone(W).
std::optional<std::vector<double>> solve(std::span<const Wrench> w, const Vec3& y) {
  const std::size_t n = w.size();
  // Rank 3: some TSP is nonzero (the first triple, for edge wrenches of two contacts).
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k)
        if (orient3d(w[i], w[j], w[k]) != 0) {
          if (!in_cone_rank3(w, y)) return std::nullopt;
          return solve_rank3(w, y);
        }
  // Rank 2: a pair with w_i × w_j ≠ 0; y must lie in their plane.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      int axis = -1;
      const Vec3 normal = w[i].cross(w[j]);
      for (int k = 0; k < 3; ++k)
        if (orient3d(w[i], w[j], kAxes[k]) != 0 &&
            (axis < 0 || std::abs(normal(k)) > std::abs(normal(axis))))
          axis = k;
      if (axis < 0) continue;
      if (orient3d(w[i], w[j], y) != 0 || !in_cone_rank2(w, y, axis)) return std::nullopt;
      return solve_rank2(w, y, axis);
    }
  // Rank 1: y must be a positive multiple of the columns' direction.
  for (std::size_t i = 0; i < n; ++i) {
    if (is_zero(w[i])) continue;
    if (!parallel_exact(w[i], y)) return std::nullopt;
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(w[i](k)) > std::abs(w[i](axis))) axis = k;
    // Every nonzero column is parallel to w_i, so nonzero in this coordinate, as y is.
    bool along = false;
    for (const Wrench& c : w) along |= c(axis) != 0.0 && (c(axis) > 0.0) == (y(axis) > 0.0);
    if (!along) return std::nullopt;
    return solve_rank1(w, y, axis);
  }
  return std::nullopt;  // every column zero
}

}  // namespace

GripForce grip_force(std::span<const Wrench> w, const Wrench& w_ext_O) {
  if (w.size() % 2 != 0) throw std::invalid_argument("grip_force: an odd number of edge wrenches");
  for (const Wrench& wi : w)
    if (!wi.allFinite()) throw std::invalid_argument("grip_force: non-finite wrench");
  if (!w_ext_O.allFinite()) throw std::invalid_argument("grip_force: non-finite w_ext");
  const std::size_t m = w.size() / 2;
  GripForce out;
  const Vec3 y = -w_ext_O;
  std::optional<std::vector<double>> x;
  if (is_zero(y)) {
    x.emplace(2 * m, 0.0);
  } else {
    x = solve(w, y);
    if (!x) return out;
  }
  FINGERGAIT_DEMAND(x->size() == 2 * m);
  out.grip = 0.0;
  out.x = std::move(*x);
  out.f_O.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    double& a = out.x[2 * i];
    double& b = out.x[2 * i + 1];
    a = std::max(a, 0.0);
    b = std::max(b, 0.0);
    out.grip = std::max(out.grip, a + b);
    out.f_O.push_back(a * w[2 * i].head<2>() + b * w[2 * i + 1].head<2>());
  }
  // A cell's solution comes from a matrix checked non-singular, with finite data.
  FINGERGAIT_DEMAND(std::isfinite(out.grip));
  return out;
}

GripForce grip_force(const Curve& curve, std::span<const double> u, double mu,
                     const Wrench& w_ext_O) {
  for (const double ui : u)
    if (!std::isfinite(ui)) throw std::invalid_argument("grip_force: non-finite parameter");
  if (!(std::isfinite(mu) && mu >= 0.0))
    throw std::invalid_argument("grip_force: mu must be finite and >= 0");
  return grip_force(grasp_map(curve, u, mu), w_ext_O);
}

}  // namespace fingergait
