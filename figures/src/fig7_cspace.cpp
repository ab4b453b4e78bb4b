// Fig. 7: the contact trajectory of a run in C_3 over Fig. 6's view (cspace_figure.h). The
// rows are first cut into the path's pieces and jumps (segment_path: geometry only), which
// are then drawn, and the legend and the magnified rolls laid out beside them.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "figure_common.h"
#include "fingergait/figures/cspace_figure.h"

namespace fingergait::figures {

using render::Color;
using render::Disk;
using render::Polyline;
using render::Scene;

namespace {

using internal::add;
using internal::Legend;
using internal::Page;
using internal::SquareLayout;

// The colour of a solid piece of the path by the fingers in touch (bit i: finger i + 1).
Color path_color(unsigned touching) {
  switch (touching & 7u) {
    case 7u:
      return {0.05f, 0.05f, 0.05f, 1.0f};
    case 3u:
      return {0.62f, 0.24f, 0.00f, 1.0f};
    case 5u:
      return {0.02f, 0.38f, 0.05f, 1.0f};
    case 6u:
      return {0.08f, 0.14f, 0.62f, 1.0f};
    default:
      return {0.50f, 0.50f, 0.50f, 1.0f};
  }
}
constexpr Color kJumpColor{0.80f, 0.00f, 0.45f, 1.0f};

// The pieces of the segment a → a + d inside the cube [0, 2π]³: split where a coordinate
// crosses 0 or 2π, each piece shifted back into the cube by whole turns.
std::vector<std::pair<Vec3, Vec3>> wrapped_pieces(const Vec3& a, const Vec3& d) {
  std::vector<double> ts{0.0, 1.0};
  for (int c = 0; c < 3; ++c) {
    if (d[c] == 0) continue;
    for (const double wall : {0.0, kTwoPi, -kTwoPi, 2 * kTwoPi}) {
      const double t = (wall - a[c]) / d[c];
      if (t > 0 && t < 1) ts.push_back(t);
    }
  }
  std::sort(ts.begin(), ts.end());
  std::vector<std::pair<Vec3, Vec3>> out;
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    if (!(ts[k + 1] > ts[k])) continue;
    const Vec3 mid = a + 0.5 * (ts[k] + ts[k + 1]) * d;
    Vec3 shift;
    for (int c = 0; c < 3; ++c) shift[c] = kTwoPi * std::floor(mid[c] / kTwoPi);
    Vec3 p = a + ts[k] * d - shift, q = a + ts[k + 1] * d - shift;
    for (int c = 0; c < 3; ++c) {
      p[c] = std::clamp(p[c], 0.0, kTwoPi);
      q[c] = std::clamp(q[c], 0.0, kTwoPi);
    }
    out.emplace_back(p, q);
  }
  return out;
}

// The difference b − a of two angles, wrapped to [−π, π).
double angle_step(double a, double b) {
  const double d = std::fmod(b - a + kPi, kTwoPi);
  return (d < 0 ? d + kTwoPi : d) - kPi;
}

// The path of the rows, cut as the header says; nothing drawn yet (no items).
struct CspacePath {
  std::vector<CspacePiece> pieces;                                // the solid pieces, in order
  std::vector<CspaceJump> jumps;                                  // finger, row, from and to
  std::vector<std::vector<std::pair<Vec3, Vec3>>> jump_segments;  // each jump, cut at the faces
  Vec3 end;                                                       // the last row's point
};

CspacePath segment_path(const std::vector<sim::TrajectoryRow>& rows, double jump_threshold) {
  CspacePath path;
  // The held u of fingers out of touch: before the first contact, that of the first contact.
  std::array<double, 3> held{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < 3; ++i)
    for (const sim::TrajectoryRow& r : rows)
      if (r.contacts[i].touching) {
        held[i] = wrap_parameter(r.contacts[i].u);
        break;
      }
  CspacePiece cur;
  bool open = false;
  auto flush = [&] {
    if (open && cur.points.size() >= 2) path.pieces.push_back(std::move(cur));
    cur = CspacePiece{};
    open = false;
  };
  Vec3 prev(held[0], held[1], held[2]);
  unsigned prev_mask = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    // The row's point, the fingers in touch, and the finger that jumped (-1: none).
    unsigned mask = 0;
    Vec3 p;
    int jumped = -1;
    for (std::size_t i = 0; i < 3; ++i) {
      const sim::Contact& c = rows[r].contacts[i];
      if (c.touching) {
        mask |= 1u << i;
        const double u = wrap_parameter(c.u);
        const bool was = r > 0 && (prev_mask & (1u << i));
        const double step = std::fabs(angle_step(held[i], u));
        if (r > 0 && ((!was && step > 1e-9) || (was && step > jump_threshold)))
          jumped = static_cast<int>(i);
        held[i] = u;
      }
      p[static_cast<int>(i)] = held[i];
    }
    if (r > 0) {
      const Vec3 d(angle_step(prev[0], p[0]), angle_step(prev[1], p[1]), angle_step(prev[2], p[2]));
      if (jumped >= 0) {
        // A gait jump ends the piece.
        flush();
        CspaceJump j;
        j.finger = jumped;
        j.row = r;
        j.from = prev;
        j.to = p;
        path.jumps.push_back(j);
        path.jump_segments.push_back(wrapped_pieces(prev, d));
      } else if (d.squaredNorm() > 0) {
        // A solid step: a new piece where the fingers in touch change or the step wraps.
        const unsigned both = mask & prev_mask;
        if (open && both != cur.touching) flush();
        if (!open) {
          cur.points.clear();
          cur.points.push_back(prev);
        }
        open = true;
        cur.touching = both;
        const auto parts = wrapped_pieces(prev, d);
        for (std::size_t k = 0; k < parts.size(); ++k) {
          if (k > 0) {
            flush();
            open = true;
            cur.touching = both;
            cur.points.push_back(parts[k].first);
          }
          cur.points.push_back(parts[k].second);
        }
        // The row's own point, not its recomputation from prev + d, where they agree.
        if ((cur.points.back() - p).norm() < 1e-9) cur.points.back() = p;
      }
    }
    prev = p;
    prev_mask = mask;
  }
  flush();
  path.end = prev;
  return path;
}

// The path's pens, from the image's scale (s) and the view's (pixels per world unit).
struct PathStyle {
  double line_w, dash_w;  // pixels
  double marker_r;        // world
  double dash, gap;       // world: a gait jump's dashes and the gaps between them
};

PathStyle path_style(const SquareLayout& l, const Page& page) {
  return {3.0 * l.s, 2.2 * l.s, 3.2 * l.s / page.scale(), 7.0 * l.s / page.scale(),
          5.0 * l.s / page.scale()};
}

// The solid pieces (their items set), then the jumps over them: dashes, then the markers.
void draw_path(CspaceFigure& out, CspacePath& path, const SquareLayout& l, const PathStyle& pen) {
  Scene& scene = out.figure.scene;
  for (CspacePiece& piece : path.pieces) {
    Polyline p;
    p.points.reserve(piece.points.size());
    for (const Vec3& q : piece.points) p.points.push_back(c3_project(q));
    p.color = path_color(piece.touching);
    p.width = pen.line_w;
    piece.item = scene.items.size();
    add(scene, std::move(p));
  }
  for (std::size_t k = 0; k < path.jumps.size(); ++k) {
    CspaceJump& j = path.jumps[k];
    for (const auto& [a, b] : path.jump_segments[k]) {
      const Vec2 pa = c3_project(a), pb = c3_project(b);
      const double len = (pb - pa).norm();
      for (double s = 0; s < len; s += pen.dash + pen.gap) {
        const double e = std::min(len, s + pen.dash);
        Polyline seg;
        seg.points = {pa + (s / len) * (pb - pa), pa + (e / len) * (pb - pa)};
        seg.color = kJumpColor;
        seg.width = pen.dash_w;
        j.dashes.push_back(scene.items.size());
        add(scene, std::move(seg));
      }
    }
    j.markers[0] = scene.items.size();
    add(scene, Disk{c3_project(j.from), pen.marker_r, Color{1, 1, 1, 1}, kJumpColor, 2.0 * l.s});
    j.markers[1] = scene.items.size();
    add(scene, Disk{c3_project(j.to), pen.marker_r, kJumpColor, kJumpColor, 1.0 * l.s});
  }
  out.pieces = std::move(path.pieces);
  out.jumps = std::move(path.jumps);
}

// The run's start (hollow) and end (filled), labelled.
void draw_ends(CspaceFigure& out, Page& page, const SquareLayout& l, const PathStyle& pen,
               const Vec3& end) {
  Scene& scene = out.figure.scene;
  Vec3 first;
  for (int i = 0; i < 3; ++i) first[i] = 0;
  if (!out.pieces.empty()) first = out.pieces.front().points.front();
  const Vec2 s0 = page.px(c3_project(first)), s1 = page.px(c3_project(end));
  add(scene, Disk{c3_project(first), 1.2 * pen.marker_r, Color{1, 1, 1, 1}, kFigureInk, 2.0 * l.s});
  add(scene, Disk{c3_project(end), 1.2 * pen.marker_r, kFigureInk, kFigureInk, 1.0 * l.s});
  page.label(s0.x() + 9 * l.s, s0.y() - 6 * l.s, "start", 13 * l.s);
  page.label(s1.x() + 9 * l.s, s1.y() - 6 * l.s, "end", 13 * l.s);
}

// The legend's path rows from y: the kinds of piece present, then the jumps (a dashed
// stroke, the two markers) if there are any. Returns the next row's baseline.
double path_legend(CspaceFigure& out, Page& page, const Legend& legend, const PathStyle& pen,
                   double y) {
  const SquareLayout& l = legend.l;
  unsigned present = 0;
  for (const CspacePiece& pc : out.pieces) present |= 1u << (pc.touching & 7u);
  const std::array<std::pair<unsigned, std::string>, 5> kinds{{{7u, "fingers 1, 2, 3 in touch"},
                                                               {3u, "fingers 1, 2 in touch"},
                                                               {5u, "fingers 1, 3 in touch"},
                                                               {6u, "fingers 2, 3 in touch"},
                                                               {0u, "fewer in touch"}}};
  for (const auto& [m, text] : kinds) {
    const bool has = m == 0 ? (present & ~((1u << 7) | (1u << 3) | (1u << 5) | (1u << 6))) != 0
                            : (present & (1u << m)) != 0;
    if (!has) continue;
    legend.line(y, path_color(m), pen.line_w, text);
    y += legend.row;
  }
  if (!out.jumps.empty()) {
    for (int d = 0; d < 3; ++d) {
      const double x = l.legend_x + d * 11 * l.s;
      page.line_px(Vec2(x, y - 5 * l.s), Vec2(x + 7 * l.s, y - 5 * l.s), kJumpColor, pen.dash_w);
    }
    page.label(l.legend_x + legend.sw + 10 * l.s, y, "gait: a finger moves", legend.size);
    y += legend.row;
    const Vec2 w0 = page.world(l.legend_x + 8 * l.s, y - 5 * l.s);
    const Vec2 w1 = page.world(l.legend_x + 24 * l.s, y - 5 * l.s);
    add(out.figure.scene, Disk{w0, pen.marker_r, Color{1, 1, 1, 1}, kJumpColor, 2.0 * l.s});
    add(out.figure.scene, Disk{w1, pen.marker_r, kJumpColor, kJumpColor, 1.0 * l.s});
    page.label(l.legend_x + legend.sw + 10 * l.s, y, "lift ○, new contact ●", legend.size);
    y += legend.row;
  }
  return y;
}

// The legend's region rows from y, in the voxels' lightened colours, and the note on the
// torus and the atlas. Returns the baseline under the note.
double region_legend(const CspaceFigure& out, const Legend& legend, const CspaceOptions& opt,
                     std::size_t n, double y) {
  const float lt = std::clamp(opt.lighten, 0.0f, 1.0f);
  for (const auto& [value, text] : internal::fc2_region_entries()) {
    legend.swatch(y, internal::lightened(atlas_cell_color(3, value), lt), text);
    y += legend.row;
  }
  y += 0.6 * legend.row;
  const int k = out.figure.subsample;
  legend.note(y, "u mod 2π; the path breaks where");
  legend.note(y + 0.9 * legend.row, "it wraps round the torus");
  legend.note(y + 1.8 * legend.row,
              "N = " + std::to_string(n) + (k == 1 ? "" : ", one cell in " + std::to_string(k)));
  return y + 3.2 * legend.row;
}

// The rolls magnified, under the legend from y down (the pieces are a few pixels long in
// the cube): each piece along which two fingers or more touch, in a box of its own, its
// projection scaled to fill the box, numbered in order with its magnification against the
// cube; as many as fit, three to a row.
void cspace_insets(CspaceFigure& out, Page& page, const SquareLayout& l, const CspaceOptions& opt,
                   double y, double line_w) {
  std::vector<std::size_t> rolls;
  for (std::size_t k = 0; k < out.pieces.size(); ++k)
    if (std::popcount(out.pieces[k].touching & 7u) >= 2 && out.pieces[k].points.size() >= 2)
      rolls.push_back(k);
  const double x0 = l.legend_x, x1 = opt.width - 12 * l.s, y_end = opt.height - 8 * l.s;
  const int columns = 3;
  const double gap = 8 * l.s, box = (x1 - x0 - (columns - 1) * gap) / columns;
  const double cell = box + 20 * l.s;  // a box and its caption
  if (rolls.empty() || box < 30 * l.s || y + 14 * l.s + cell > y_end) return;
  page.label(x0, y, "the rolls, magnified", 14 * l.s);
  y += 12 * l.s;
  const std::size_t fit =
      static_cast<std::size_t>(columns) * static_cast<std::size_t>((y_end - y) / cell);
  const std::size_t shown = std::min(rolls.size(), fit);
  for (std::size_t n = 0; n < shown; ++n) {
    const CspacePiece& piece = out.pieces[rolls[n]];
    const double bx = x0 + static_cast<double>(n % columns) * (box + gap);
    const double by = y + static_cast<double>(n / columns) * cell;
    page.rect_px(bx, by, bx + box, by + box, Color{1, 1, 1, 1}, kFigureInk);
    // The piece's projection, in the cube's world units, and its extent.
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Vec2 lo(kInf, kInf), hi(-kInf, -kInf);
    std::vector<Vec2> w;
    for (const Vec3& p : piece.points) {
      w.push_back(c3_project(p));
      lo = lo.cwiseMin(w.back());
      hi = hi.cwiseMax(w.back());
    }
    const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-12});
    const double px_per_unit = (box - 10 * l.s) / extent;
    const Vec2 mid = 0.5 * (lo + hi);
    Polyline line;
    line.color = path_color(piece.touching);
    line.width = 0.7 * line_w;
    for (const Vec2& p : w)
      line.points.push_back(page.world(bx + 0.5 * box + px_per_unit * (p.x() - mid.x()),
                                       by + 0.5 * box - px_per_unit * (p.y() - mid.y())));
    const Vec2 start = line.points.front();
    add(out.figure.scene, std::move(line));
    add(out.figure.scene,
        Disk{start, 2.5 * l.s / page.scale(), Color{1, 1, 1, 1}, kFigureInk, 1.5 * l.s});
    char caption[48];
    std::snprintf(caption, sizeof caption, "%zu  ×%.0f", n + 1, px_per_unit / page.scale());
    page.label(bx, by + box + 15 * l.s, caption, 11.5 * l.s);
  }
  if (shown < rolls.size())
    page.label(x0, y_end, "and " + std::to_string(rolls.size() - shown) + " more", 11.5 * l.s);
}

}  // namespace

CspaceFigure cspace_figure(const Curve& curve, double mu, const Atlas& atlas,
                           const std::vector<sim::TrajectoryRow>& rows, const CspaceOptions& opt) {
  if (opt.width < 320 || opt.height < 240)
    throw std::invalid_argument("cspace_figure: image " + std::to_string(opt.width) + "x" +
                                std::to_string(opt.height) + " is smaller than 320x240");
  const std::size_t n = atlas.shape.empty() ? 0 : atlas.shape[0];
  if (n == 0 || atlas.shape != std::vector<std::size_t>(3, n) || atlas.cells.size() != n * n * n)
    throw std::invalid_argument("cspace_figure: the atlas is not a three-finger volume");
  if (rows.empty()) throw std::invalid_argument("cspace_figure: no rows");
  for (const sim::TrajectoryRow& r : rows) {
    if (r.contacts.size() != 3)
      throw std::invalid_argument("cspace_figure: a row does not have 3 contacts");
    for (const sim::Contact& c : r.contacts)
      if (c.touching && !std::isfinite(c.u))
        throw std::invalid_argument("cspace_figure: a touching contact's u is not finite");
  }

  // The cube and its voxels, as Fig. 6 draws them but lighter.
  CspaceFigure out;
  AtlasFigure& fig = out.figure;
  fig.width = opt.width;
  fig.height = opt.height;
  fig.scene.background = kAtlasBackground;
  const SquareLayout l = internal::square_layout(opt.width, opt.height);
  Page page(fig.scene, opt.width, opt.height);
  AtlasFigureOptions aopt;
  aopt.width = opt.width;
  aopt.height = opt.height;
  aopt.max_faces = opt.max_faces;
  internal::volume_body(fig, page, l, atlas, aopt, std::clamp(opt.lighten, 0.0f, 1.0f));

  // The path over them.
  CspacePath path = segment_path(rows, opt.jump_threshold);
  const PathStyle pen = path_style(l, page);
  draw_path(out, path, l, pen);
  draw_ends(out, page, l, pen, path.end);

  // The title, the legend and the rolls magnified under it.
  internal::title(page, l, opt.width,
                  "Contact trajectory in C" + internal::sub(3) + " over the FC-2 regions — " +
                      internal::object_text(curve, mu));
  const Legend legend(page, l);
  double y = path_legend(out, page, legend, pen, legend.top);
  y += 0.4 * legend.row;
  y = region_legend(out, legend, opt, n, y);
  cspace_insets(out, page, l, opt, y, pen.line_w);
  return out;
}

}  // namespace fingergait::figures
