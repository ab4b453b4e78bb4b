#include "figure_common.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "fingergait/core/io.h"

namespace fingergait::figures {

using render::Color;
using render::FilledPolygon;
using render::Label;
using render::Polyline;
using render::Scene;

namespace internal {
namespace {

const char* const kSub[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};

const std::array<std::pair<double, const char*>, 5> kTicks{
    {{0.0, "0"}, {0.5 * kPi, "π/2"}, {kPi, "π"}, {1.5 * kPi, "3π/2"}, {kTwoPi, "2π"}}};

// The shaded cells of an (N, N) map, see square_cells.
void shade_cells(Scene& scene, int fingers, const Atlas& atlas, std::size_t n) {
  const double h = kTwoPi / static_cast<double>(n);
  struct Run {
    std::size_t begin, end, row0;
    std::uint8_t value;
  };
  std::vector<Run> open, next;
  auto close = [&](const Run& r, std::size_t row_end) {
    add(scene, rect(static_cast<double>(r.row0) * h, static_cast<double>(r.begin) * h,
                    static_cast<double>(row_end) * h, static_cast<double>(r.end) * h,
                    atlas_cell_color(fingers, r.value)));
  };
  for (std::size_t i1 = 0; i1 <= n; ++i1) {
    // The runs of row i1 (none past the last row), merged with the open ones.
    next.clear();
    std::size_t k = 0;
    const std::uint8_t* row = i1 < n ? atlas.cells.data() + i1 * n : nullptr;
    for (std::size_t i2 = 0; row && i2 < n;) {
      const std::uint8_t v = row[i2];
      if (v == 0) {
        ++i2;
        continue;
      }
      std::size_t e = i2 + 1;
      while (e < n && row[e] == v) ++e;
      while (k < open.size() && open[k].begin < i2) close(open[k++], i1);
      if (k < open.size() && open[k].begin == i2 && open[k].end == e && open[k].value == v) {
        next.push_back(open[k++]);
      } else {
        next.push_back({i2, e, i1, v});
      }
      i2 = e;
    }
    while (k < open.size()) close(open[k++], i1);
    std::swap(open, next);
  }
}

}  // namespace

std::string sub(int digit) { return kSub[digit % 10]; }

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

double text_width(const std::string& text, double size) {
  std::size_t glyphs = 0;
  for (const unsigned char c : text) glyphs += (c & 0xC0) != 0x80;
  return 0.6 * size * static_cast<double>(glyphs);
}

Color shaded(Color c, float f) { return {c.r * f, c.g * f, c.b * f, c.a}; }

Color lightened(Color c, float f) {
  c.r += f * (1.0f - c.r), c.g += f * (1.0f - c.g);
  c.b += f * (1.0f - c.b);
  return c;
}

FilledPolygon rect(double x0, double y0, double x1, double y1, Color fill) {
  FilledPolygon p;
  p.points = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
  p.fill = fill;
  return p;
}

void Page::fit(double wx0, double wx1, double wy0, double wy1, double px0, double px1, double py0,
               double py1) {
  const double s = std::min((px1 - px0) / (wx1 - wx0), (py1 - py0) / (wy1 - wy0));
  const double cx = 0.5 * (wx0 + wx1), cy = 0.5 * (wy0 + wy1);
  const double pcx = 0.5 * (px0 + px1), pcy = 0.5 * (py0 + py1);
  scene_.view.x_min = cx - pcx / s;
  scene_.view.x_max = cx + (width_ - pcx) / s;
  scene_.view.y_max = cy + pcy / s;
  scene_.view.y_min = cy - (height_ - pcy) / s;
  map_ = pixel_map(scene_.view, width_, height_);
}

void Page::label(double x, double y, const std::string& text, double size, Color c) {
  add(scene_, Label{x, y, text, size, c});
}

void Page::label_centred(double x, double y, const std::string& text, double size) {
  label(x - 0.5 * text_width(text, size), y, text, size);
}

void Page::label_right(double x, double y, const std::string& text, double size) {
  label(x - text_width(text, size), y, text, size);
}

void Page::line_px(const Vec2& a, const Vec2& b, Color c, double width) {
  Polyline l;
  l.points = {world(a.x(), a.y()), world(b.x(), b.y())};
  l.color = c;
  l.width = width;
  add(scene_, std::move(l));
}

void Page::rect_px(double x0, double y0, double x1, double y1, Color fill, Color outline) {
  const Vec2 a = world(x0, y1), b = world(x1, y0);
  FilledPolygon p = rect(a.x(), a.y(), b.x(), b.y(), fill);
  p.outline = outline;
  p.outline_width = outline.a > 0 ? 1.0 : 0.0;
  add(scene_, std::move(p));
}

SquareLayout square_layout(int width, int height) {
  SquareLayout l;
  l.s = height / 720.0;
  l.left = 90 * l.s;
  l.top = 70 * l.s;
  l.side = std::min(height - 160 * l.s, width - 400 * l.s);
  l.legend_x = l.left + l.side + 30 * l.s;
  return l;
}

void square_axes(Page& page, Scene& scene, const SquareLayout& l, const std::string& x_name,
                 const std::string& y_name) {
  Polyline frame;
  frame.points = {Vec2(0, 0), Vec2(kTwoPi, 0), Vec2(kTwoPi, kTwoPi), Vec2(0, kTwoPi)};
  frame.closed = true;
  frame.color = kFigureInk;
  frame.width = 1.5 * l.s;
  add(scene, std::move(frame));

  const double tick = 6 * l.s, size = 15 * l.s;
  for (const auto& [u, text] : kTicks) {
    // u1 ticks below the square, u2 ticks to its left.
    const Vec2 xb = page.px(Vec2(u, 0)), yl = page.px(Vec2(0, u));
    page.line_px(xb, xb + Vec2(0, tick), kFigureInk, 1.2 * l.s);
    page.label_centred(xb.x(), xb.y() + tick + 4 * l.s + size, text, size);
    page.line_px(yl, yl - Vec2(tick, 0), kFigureInk, 1.2 * l.s);
    page.label_right(yl.x() - tick - 5 * l.s, yl.y() + 0.35 * size, text, size);
  }
  const double name = 18 * l.s;
  const Vec2 bottom = page.px(Vec2(kPi, 0)), left = page.px(Vec2(0, kPi));
  page.label_centred(bottom.x(), bottom.y() + tick + 4 * l.s + size + 10 * l.s + name, x_name,
                     name);
  page.label(left.x() - tick - 5 * l.s - text_width("3π/2", size) - 12 * l.s - 1.2 * name,
             left.y() + 0.35 * name, y_name, name);
}

void square_cells(AtlasFigure& fig, Page& page, const SquareLayout& l, int fingers,
                  const Atlas& atlas) {
  page.fit(0, kTwoPi, 0, kTwoPi, l.left, l.left + l.side, l.top, l.top + l.side);
  fig.cells_begin = fig.scene.items.size();
  shade_cells(fig.scene, fingers, atlas, atlas.shape[0]);
  fig.cells_end = fig.scene.items.size();
}

void title(Page& page, const SquareLayout& l, int width, const std::string& text) {
  const double room = width - 20 * l.s;
  const double size =
      std::min(20 * l.s, 20 * l.s * room / std::max(1.0, text_width(text, 20 * l.s)));
  page.label(std::max(10 * l.s, 0.5 * width - 0.5 * text_width(text, size)), 40 * l.s, text, size);
}

std::string object_text(const Curve& curve, double mu) {
  std::string spec = curve.spec();
  constexpr std::string_view kPoints = "points:";
  if (spec.rfind(kPoints, 0) == 0)
    spec = std::string(kPoints) +
           std::filesystem::path(spec.substr(kPoints.size())).filename().string();
  return spec + ", μ = " + format_double(mu);
}

Legend::Legend(Page& p, const SquareLayout& layout)
    : page(p), l(layout), size(14 * l.s), row(26 * l.s), sw(30 * l.s), top(l.top + 20 * l.s) {}

void Legend::swatch(double y, Color fill, const std::string& text) const {
  page.rect_px(l.legend_x, y - 12 * l.s, l.legend_x + sw, y + 2 * l.s, fill, kFigureInk);
  page.label(l.legend_x + sw + 10 * l.s, y, text, size);
}

void Legend::line(double y, Color color, double width, const std::string& text) const {
  page.line_px(Vec2(l.legend_x, y - 5 * l.s), Vec2(l.legend_x + sw, y - 5 * l.s), color, width);
  page.label(l.legend_x + sw + 10 * l.s, y, text, size);
}

void Legend::note(double y, const std::string& text) const {
  page.label(l.legend_x, y, text, 0.9 * size);
}

std::array<std::pair<std::uint8_t, std::string>, 4> fc2_region_entries() {
  return {{{kPair12, "F" + sub(1) + sub(2) + ": fingers 1, 2"},
           {kPair13, "F" + sub(1) + sub(3) + ": fingers 1, 3"},
           {kPair23, "F" + sub(2) + sub(3) + ": fingers 2, 3"},
           {kPair12 | kPair13, "two FC-2 sets (gait transition)"}}};
}

Camera::Camera(double azimuth, double elevation) {
  const double ca = std::cos(azimuth), sa = std::sin(azimuth);
  const double ce = std::cos(elevation), se = std::sin(elevation);
  e = Vec3(ce * ca, ce * sa, se);
  right = Vec3(-sa, ca, 0);
  up = Vec3(-se * ca, -se * sa, ce);
}

const Camera& c3_camera() {
  static const Camera cam(-55.0 * kPi / 180.0, 24.0 * kPi / 180.0);
  return cam;
}

namespace {

// Along each axis, the sign of the normal of the faces that face the viewer.
using Facing = std::array<int, 3>;

// A voxel of the subsampled volume that shows a face, and its depth along the view.
struct Voxel {
  double depth;
  std::uint32_t a, b, c;
  std::uint8_t value, faces;  // faces: bit d set when the face along axis d is drawn
};

// The voxels that show a face, voxel a along an axis covering cells [a k, min((a + 1) k, N))
// with the value of the cell nearest its middle, k grown until the faces fit the budget.
struct Subsampled {
  std::vector<Voxel> voxels;
  std::size_t k = 1;
  std::size_t face_count = 0;
};

Subsampled visible_voxels(const Atlas& atlas, const Camera& cam, const Facing& facing,
                          std::size_t max_faces) {
  const std::size_t n = atlas.shape[0];
  Subsampled out;
  std::vector<Voxel>& voxels = out.voxels;
  std::size_t k = std::max<std::size_t>(1, (n + 127) / 128), m = 0, face_count = 0;
  std::vector<std::uint8_t> grid;
  for (;; ++k) {
    m = (n + k - 1) / k;
    grid.assign(m * m * m, 0);
    auto mid = [&](std::size_t v) { return std::min(v * k + k / 2, n - 1); };
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b)
        for (std::size_t c = 0; c < m; ++c) {
          grid[(a * m + b) * m + c] = atlas.cells[(mid(a) * n + mid(b)) * n + mid(c)] & 7;
        }
    voxels.clear();
    face_count = 0;
    auto empty = [&](std::size_t a, std::size_t b, std::size_t c, int axis) {
      std::array<std::size_t, 3> q{a, b, c};
      const std::size_t ax = static_cast<std::size_t>(axis);
      if (facing[ax] > 0 ? q[ax] + 1 == m : q[ax] == 0) return true;
      q[ax] = facing[ax] > 0 ? q[ax] + 1 : q[ax] - 1;
      return grid[(q[0] * m + q[1]) * m + q[2]] == 0;
    };
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b)
        for (std::size_t c = 0; c < m; ++c) {
          const std::uint8_t v = grid[(a * m + b) * m + c];
          if (v == 0) continue;
          std::uint8_t faces = 0;
          for (int d = 0; d < 3; ++d)
            if (empty(a, b, c, d)) faces |= static_cast<std::uint8_t>(1 << d);
          if (faces == 0) continue;
          face_count += static_cast<std::size_t>(std::popcount(faces));
          const Vec3 centre(a + 0.5, b + 0.5, c + 0.5);
          voxels.push_back({cam.e.dot(centre), static_cast<std::uint32_t>(a),
                            static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(c), v,
                            faces});
        }
    if (face_count <= max_faces || m <= 8) break;
  }
  out.k = k;
  out.face_count = face_count;
  return out;
}

// An edge of the cube [0, 2π]³ from p to q.
void cube_edge(Scene& scene, const Camera& cam, const Vec3& p, const Vec3& q, Color c, double w) {
  Polyline e;
  e.points = {cam.project(p), cam.project(q)};
  e.color = c;
  e.width = w;
  add(scene, std::move(e));
}

// The voxels' visible faces, back to front. Painter's order: for unit cubes of one grid seen
// orthographically, any two whose images overlap are separated by a grid plane, and the one
// on the viewer's side has the larger e · centre; so ascending depth draws back to front.
void draw_voxels(Scene& scene, const Camera& cam, const Facing& facing, Subsampled& subsampled,
                 std::size_t n, float lighten) {
  const std::size_t k = subsampled.k;
  const double h = kTwoPi / static_cast<double>(n);
  auto edge = [&](std::size_t v) { return static_cast<double>(std::min(v * k, n)) * h; };
  const std::array<float, 3> light{0.80f, 0.64f, 1.0f};
  std::vector<Voxel>& voxels = subsampled.voxels;
  std::sort(voxels.begin(), voxels.end(), [](const Voxel& p, const Voxel& q) {
    return p.depth < q.depth ||
           (p.depth == q.depth && std::tie(p.a, p.b, p.c) < std::tie(q.a, q.b, q.c));
  });
  scene.items.reserve(scene.items.size() + subsampled.face_count + 64);
  for (const Voxel& v : voxels) {
    const std::array<double, 3> lo{edge(v.a), edge(v.b), edge(v.c)};
    const std::array<double, 3> hi{edge(v.a + 1), edge(v.b + 1), edge(v.c + 1)};
    const Color base = atlas_cell_color(3, v.value);
    for (int d = 0; d < 3; ++d) {
      if (!(v.faces & (1 << d))) continue;
      // The face at the facing side along axis d, its corners in order around it.
      const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
      Vec3 p;
      p[d] = facing[static_cast<std::size_t>(d)] > 0 ? hi[static_cast<std::size_t>(d)]
                                                     : lo[static_cast<std::size_t>(d)];
      FilledPolygon f;
      f.points.reserve(4);
      const std::array<std::pair<int, int>, 4> corners{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
      for (const auto& [s1, s2] : corners) {
        p[e1] = s1 ? hi[static_cast<std::size_t>(e1)] : lo[static_cast<std::size_t>(e1)];
        p[e2] = s2 ? hi[static_cast<std::size_t>(e2)] : lo[static_cast<std::size_t>(e2)];
        f.points.push_back(cam.project(p));
      }
      f.fill = shaded(base, light[static_cast<std::size_t>(d)]);
      if (lighten > 0) f.fill = lightened(f.fill, lighten);
      add(scene, std::move(f));
    }
  }
}

// Axis ticks along three front edges: u1 and u2 along the bottom edges nearest the viewer, u3
// up the front vertical edge on the left.
void volume_axes(Page& page, const SquareLayout& l, const Camera& cam, const Facing& facing) {
  const double size = 14 * l.s, name = 18 * l.s;
  auto axis = [&](const Vec3& from, int d, const Vec2& out_px, const std::string& label) {
    const std::array<std::pair<double, const char*>, 3> ticks{
        {{0.0, "0"}, {kPi, "π"}, {kTwoPi, "2π"}}};
    for (const auto& [u, text] : ticks) {
      Vec3 p = from;
      p[d] = u;
      const Vec2 a = page.px(cam.project(p));
      page.line_px(a, a + 6 * l.s * out_px, kFigureInk, 1.2 * l.s);
      const Vec2 t = a + 22 * l.s * out_px;
      page.label_centred(t.x(), t.y() + 0.35 * size, text, size);
    }
    Vec3 mid = from;
    mid[d] = 0.5 * kTwoPi;
    const Vec2 t = page.px(cam.project(mid)) + 50 * l.s * out_px;
    page.label_centred(t.x(), t.y() + 0.35 * name, label, name);
  };
  // The bottom front corner (the one nearest the viewer at the bottom).
  const Vec3 front(facing[0] > 0 ? kTwoPi : 0, facing[1] > 0 ? kTwoPi : 0, 0);
  auto outward = [&](int d) {
    // Perpendicular to the edge's image, away from the image of the cube's centre.
    Vec3 p = front, q = front, mid = front;
    p[d] = 0;
    q[d] = kTwoPi;
    mid[d] = kPi;
    const Vec2 dir = (page.px(cam.project(q)) - page.px(cam.project(p))).normalized();
    const Vec2 away = page.px(cam.project(mid)) - page.px(cam.project(Vec3(kPi, kPi, kPi)));
    Vec2 nrm(-dir.y(), dir.x());
    if (nrm.dot(away) < 0) nrm = -nrm;
    return nrm;
  };
  axis(front, 0, outward(0), "u" + sub(1));
  axis(front, 1, outward(1), "u" + sub(2));
  Vec3 vertical = front;
  vertical[0] = facing[0] > 0 ? 0 : kTwoPi;  // the left front vertical edge
  axis(vertical, 2, Vec2(-1, 0), "u" + sub(3));
}

}  // namespace

void volume_body(AtlasFigure& fig, Page& page, const SquareLayout& l, const Atlas& atlas,
                 const AtlasFigureOptions& opt, float lighten) {
  Scene& scene = fig.scene;
  const Camera& cam = c3_camera();
  const std::size_t n = atlas.shape[0];

  // Fit the projected cube into the plotting area left of the legend.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (int c = 0; c < 8; ++c) {
    const Vec2 p = cam.project(Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1) * kTwoPi);
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  page.fit(x0, x1, y0, y1, 70 * l.s, l.legend_x - 50 * l.s, 80 * l.s, opt.height - 60 * l.s);

  const Facing facing{cam.e.x() > 0 ? 1 : -1, cam.e.y() > 0 ? 1 : -1, cam.e.z() > 0 ? 1 : -1};
  Subsampled voxels = visible_voxels(atlas, cam, facing, opt.max_faces);
  fig.subsample = static_cast<int>(voxels.k);

  // The cube's three back edges first: the voxels cover them.
  const Vec3 back(facing[0] > 0 ? 0 : kTwoPi, facing[1] > 0 ? 0 : kTwoPi,
                  facing[2] > 0 ? 0 : kTwoPi);
  for (int d = 0; d < 3; ++d) {
    Vec3 q = back;
    q[d] = kTwoPi - back[d];
    cube_edge(scene, cam, back, q, kBackEdge, 1.0 * l.s);
  }

  fig.cells_begin = scene.items.size();
  draw_voxels(scene, cam, facing, voxels, n, lighten);
  fig.cells_end = scene.items.size();

  // The other nine edges on top.
  for (int c = 0; c < 8; ++c) {
    const Vec3 p(c & 1 ? kTwoPi : 0, c & 2 ? kTwoPi : 0, c & 4 ? kTwoPi : 0);
    for (int d = 0; d < 3; ++d) {
      if (p[d] != 0) continue;
      Vec3 q = p;
      q[d] = kTwoPi;
      if (p == back || q == back) continue;
      cube_edge(scene, cam, p, q, kFigureInk, 1.3 * l.s);
    }
  }

  volume_axes(page, l, cam, facing);
}

}  // namespace internal
}  // namespace fingergait::figures
