// Fig. 2: the FC-regions of C_2 and its four FC-curves, contoured from their equations
// (atlas_figure.h describes both).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#include "figure_common.h"
#include "fingergait/core/wrench.h"
#include "fingergait/figures/atlas_figure.h"

namespace fingergait::figures {

using render::Color;
using render::Polyline;
using render::Scene;

namespace {

using internal::sub;

// The FC-curves' colours, one per surface of fc_surfaces(2), in its order.
constexpr std::array<Color, 4> kCurveColors{{{0.84f, 0.15f, 0.16f, 1.0f},
                                             {0.10f, 0.55f, 0.10f, 1.0f},
                                             {0.10f, 0.30f, 0.80f, 1.0f},
                                             {0.85f, 0.50f, 0.00f, 1.0f}}};

// Douglas–Peucker: the points of `line` needed to keep every dropped point within `tol`
// of the simplified polyline. The ends are kept.
std::vector<Vec2> simplify(const std::vector<Vec2>& line, double tol) {
  if (line.size() <= 2) return line;
  std::vector<bool> keep(line.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, line.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const Vec2 d = line[b] - line[a];
    const double len = d.norm();
    double worst = -1;
    std::size_t at = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const Vec2 r = line[k] - line[a];
      const double dist = len > 0 ? std::fabs(cross2(d, r)) / len : r.norm();
      if (dist > worst) worst = dist, at = k;
    }
    if (worst > tol) {
      keep[at] = true;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < line.size(); ++k)
    if (keep[k]) out.push_back(line[k]);
  return out;
}

std::string curve_legend(const FcSurface& s) {
  const std::string i = sub(s.contacts[0] + 1), j = sub(s.contacts[1] + 1);
  const bool plus = s.base == BaseEquation::k4_1;
  return "(w" + i + "⁺ × w" + i + "⁻)·w" + j + (plus ? "⁺" : "⁻") + " = 0   (" +
         std::string(equation_number(s.base)) + ")";
}

// Contouring of one sampled function g on the (G + 1)² nodes, see the header.
class Contour {
 public:
  Contour(int g, std::vector<double> values, std::function<double(const Vec2&)> fn)
      : g_(g), v_(std::move(values)), fn_(std::move(fn)) {}

  std::vector<std::vector<Vec2>> polylines() {
    for (int j = 0; j < g_; ++j) {
      for (int i = 0; i < g_; ++i) {
        const double c00 = at(i, j), c10 = at(i + 1, j), c11 = at(i + 1, j + 1), c01 = at(i, j + 1);
        if (!std::isfinite(c00) || !std::isfinite(c10) || !std::isfinite(c11) ||
            !std::isfinite(c01))
          continue;
        const bool s00 = c00 >= 0, s10 = c10 >= 0, s11 = c11 >= 0, s01 = c01 >= 0;
        if (s00 == s10 && s10 == s11 && s11 == s01) continue;
        // Edges: bottom, right, top, left.
        const std::array<std::uint64_t, 4> ids{h_edge(i, j), v_edge(i + 1, j), h_edge(i, j + 1),
                                               v_edge(i, j)};
        const std::array<bool, 4> cross{s00 != s10, s10 != s11, s01 != s11, s00 != s01};
        const int count = cross[0] + cross[1] + cross[2] + cross[3];
        if (count == 2) {
          int e[2], q = 0;
          for (int k = 0; k < 4; ++k)
            if (cross[static_cast<std::size_t>(k)]) e[q++] = k;
          link(ids[static_cast<std::size_t>(e[0])], ids[static_cast<std::size_t>(e[1])]);
        } else if (count == 4) {
          // A saddle: each segment cuts off a corner whose sign differs from the centre's.
          const bool sc = 0.25 * (c00 + c10 + c11 + c01) >= 0;
          if (s00 != sc) link(ids[3], ids[0]);
          if (s10 != sc) link(ids[0], ids[1]);
          if (s11 != sc) link(ids[1], ids[2]);
          if (s01 != sc) link(ids[2], ids[3]);
        }
      }
    }
    return chains();
  }

 private:
  double at(int i, int j) const {
    return v_[static_cast<std::size_t>(j) * static_cast<std::size_t>(g_ + 1) +
              static_cast<std::size_t>(i)];
  }
  std::uint64_t node_id(int i, int j) const {
    return static_cast<std::uint64_t>(j) * static_cast<std::uint64_t>(g_ + 1) +
           static_cast<std::uint64_t>(i);
  }
  std::uint64_t h_edge(int i, int j) const { return 2 * node_id(i, j); }
  std::uint64_t v_edge(int i, int j) const { return 2 * node_id(i, j) + 1; }

  // The crossing point on an edge: linear interpolation, then regula falsi (Illinois) on
  // fn within the edge.
  int point(std::uint64_t edge) {
    const auto [it, fresh] = index_.try_emplace(edge, static_cast<int>(pts_.size()));
    if (!fresh) return it->second;
    const std::uint64_t node = edge / 2;
    const int i = static_cast<int>(node % static_cast<std::uint64_t>(g_ + 1));
    const int j = static_cast<int>(node / static_cast<std::uint64_t>(g_ + 1));
    const bool vertical = edge % 2 == 1;
    const int i1 = vertical ? i : i + 1, j1 = vertical ? j + 1 : j;
    const double hstep = kTwoPi / g_;
    const Vec2 a(i * hstep, j * hstep), b(i1 * hstep, j1 * hstep);
    double ta = 0, tb = 1, fa = at(i, j), fb = at(i1, j1);
    double t = fa / (fa - fb);
    const double tol = 1e-13 * std::max(std::fabs(fa), std::fabs(fb));
    int side = 0;
    for (int it2 = 0; it2 < 8; ++it2) {
      const double f = fn_(a + t * (b - a));
      if (!std::isfinite(f)) break;
      if (std::fabs(f) <= tol) break;
      if ((f >= 0) == (fa >= 0)) {
        ta = t, fa = f;
        if (side == -1) fb *= 0.5;
        side = -1;
      } else {
        tb = t, fb = f;
        if (side == 1) fa *= 0.5;
        side = 1;
      }
      const double tn = ta + (tb - ta) * fa / (fa - fb);
      if (!(tn > ta && tn < tb)) break;
      t = tn;
    }
    pts_.push_back(a + t * (b - a));
    nbr_.push_back({-1, -1});
    return it->second;
  }
  void link(std::uint64_t ea, std::uint64_t eb) {
    const int p = point(ea), q = point(eb);
    add(p, q);
    add(q, p);
  }
  void add(int p, int q) {
    auto& n = nbr_[static_cast<std::size_t>(p)];
    (n[0] < 0 ? n[0] : n[1]) = q;
  }

  // Paths from the ends first, then the closed loops (first point repeated at the end).
  std::vector<std::vector<Vec2>> chains() {
    std::vector<std::vector<Vec2>> out;
    std::vector<bool> used(pts_.size(), false);
    auto walk = [&](int start) {
      std::vector<Vec2> line;
      int prev = -1, cur = start;
      while (cur >= 0 && !used[static_cast<std::size_t>(cur)]) {
        used[static_cast<std::size_t>(cur)] = true;
        line.push_back(pts_[static_cast<std::size_t>(cur)]);
        const auto& n = nbr_[static_cast<std::size_t>(cur)];
        const int nxt = n[0] != prev ? n[0] : n[1];
        prev = cur;
        cur = nxt;
      }
      if (cur == start) line.push_back(pts_[static_cast<std::size_t>(start)]);
      if (line.size() >= 2) out.push_back(std::move(line));
    };
    for (std::size_t p = 0; p < pts_.size(); ++p)
      if (!used[p] && nbr_[p][1] < 0) walk(static_cast<int>(p));
    for (std::size_t p = 0; p < pts_.size(); ++p)
      if (!used[p]) walk(static_cast<int>(p));
    return out;
  }

  int g_;
  std::vector<double> v_;
  std::function<double(const Vec2&)> fn_;
  std::unordered_map<std::uint64_t, int> index_;
  std::vector<Vec2> pts_;
  std::vector<std::array<int, 2>> nbr_;
};

}  // namespace

std::vector<FcCurve> fc_curves_c2(const Curve& curve, double mu, int grid) {
  if (grid < 8) throw std::invalid_argument("fc_curves_c2: grid " + std::to_string(grid) + " < 8");
  if (!std::isfinite(mu) || !(mu > 0))
    throw std::invalid_argument("fc_curves_c2: mu must be positive and finite");
  const std::size_t g1 = static_cast<std::size_t>(grid) + 1;

  // Edge wrenches and half-angle sines at the node values u = i 2π / G.
  std::vector<EdgeWrenches> w(g1);
  std::vector<double> sh(g1), ch(g1);
  for (std::size_t i = 0; i < g1; ++i) {
    const double u = kTwoPi * static_cast<double>(i) / grid;
    w[i] = edge_wrenches(curve, u, mu);
    sh[i] = std::sin(0.5 * u);
    ch[i] = std::cos(0.5 * u);
  }
  // (w^+ × w^-) at the nodes: the first factor of 4.1 and 4.2, computed as evaluate() does.
  std::vector<Wrench> normal(g1);
  for (std::size_t i = 0; i < g1; ++i) normal[i] = w[i].plus.cross(w[i].minus);

  const std::vector<FcSurface> surfaces = fc_surfaces(2);
  std::vector<FcCurve> curves(surfaces.size());
  auto contour_one = [&](std::size_t s) {
    const FcSurface& surf = surfaces[s];
    const bool plus = surf.base == BaseEquation::k4_1;
    const bool first_is_u1 = surf.contacts[0] == 0;
    // f at the nodes divided by sin((u2 − u1) / 2) = sin(u2/2) cos(u1/2) − cos(u2/2) sin(u1/2).
    std::vector<double> v(g1 * g1);
    for (std::size_t j = 0; j < g1; ++j) {
      for (std::size_t i = 0; i < g1; ++i) {
        const std::size_t a = first_is_u1 ? i : j, b = first_is_u1 ? j : i;
        const double f = normal[a].dot(plus ? w[b].plus : w[b].minus);
        v[j * g1 + i] = f / (sh[j] * ch[i] - ch[j] * sh[i]);
      }
    }
    // Nodes on the diagonal (and its wrapped corners): the mean of the u2 neighbours.
    auto fill = [&](std::size_t i, std::size_t j) {
      double sum = 0;
      int count = 0;
      if (j > 0) sum += v[(j - 1) * g1 + i], ++count;
      if (j + 1 < g1) sum += v[(j + 1) * g1 + i], ++count;
      v[j * g1 + i] = sum / count;
    };
    for (std::size_t i = 0; i < g1; ++i) fill(i, i);
    fill(0, g1 - 1);
    fill(g1 - 1, 0);

    auto fn = [&surf, &curve, mu](const Vec2& u) {
      const std::array<double, 2> q{u.x(), u.y()};
      return evaluate(surf, curve, mu, q) / std::sin(0.5 * (u.y() - u.x()));
    };
    Contour contour(grid, std::move(v), fn);
    FcCurve& c = curves[s];
    c.surface = surf;
    c.legend = curve_legend(surf);
    c.color = kCurveColors[s % kCurveColors.size()];
    c.polylines = contour.polylines();
  };

  // The four surfaces on up to four threads (evaluate and the curve are read-only).
  const std::size_t threads =
      std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, surfaces.size());
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(threads);
  for (std::size_t t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      try {
        for (std::size_t s = t; s < surfaces.size(); s += threads) contour_one(s);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  }
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return curves;
}

namespace internal {

void two_finger_figure(AtlasFigure& fig, const Curve& curve, double mu, const Atlas& atlas,
                       const AtlasFigureOptions& opt) {
  Scene& scene = fig.scene;
  const SquareLayout l = square_layout(opt.width, opt.height);
  Page page(scene, opt.width, opt.height);
  square_cells(fig, page, l, 2, atlas);

  // The FC-curves, inside the square by construction, drawn through the fewest of their
  // points that stay within a fifth of a pixel of them.
  fig.curves = fc_curves_c2(curve, mu, opt.curve_grid);
  for (const FcCurve& c : fig.curves) {
    for (const std::vector<Vec2>& pts : c.polylines) {
      Polyline p;
      p.points = simplify(pts, 0.2 / page.scale());
      p.color = c.color;
      p.width = 1.6 * l.s;
      add(scene, std::move(p));
    }
  }
  square_axes(page, scene, l, "u" + sub(1), "u" + sub(2));
  title(page, l, opt.width,
        "FC-curves and FC-regions in C" + sub(2) + " — " + object_text(curve, mu));

  // Legend: the FC shade, then each curve with its equation.
  const Legend legend(page, l);
  double y = legend.top;
  legend.swatch(y, kFcShade, "force-closure (FC-region)");
  for (const FcCurve& c : fig.curves) {
    y += legend.row;
    legend.line(y, c.color, 2.5 * l.s, c.legend);
  }
  y += 1.6 * legend.row;
  legend.note(y, "C" + sub(2) + " is the torus: opposite");
  legend.note(y + 0.9 * legend.row, "edges of the square are one.");
}

}  // namespace internal
}  // namespace fingergait::figures
