#include "fingergait/render/atlas_figure.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <variant>

#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"

namespace fingergait::render {
namespace {

// Appends one item. Constructing the variant in place (rather than moving a temporary
// variant in) also keeps GCC 12's -Wmaybe-uninitialized quiet about the vector's growth.
template <class T>
void add(Scene& scene, T&& item) {
  scene.items.emplace_back(std::in_place_type<std::decay_t<T>>, std::forward<T>(item));
}

// The FC-curves' colours, one per surface of fc_surfaces(2), in its order.
constexpr std::array<Color, 4> kCurveColors{{{0.84f, 0.15f, 0.16f, 1.0f},
                                             {0.10f, 0.55f, 0.10f, 1.0f},
                                             {0.10f, 0.30f, 0.80f, 1.0f},
                                             {0.85f, 0.50f, 0.00f, 1.0f}}};
constexpr Color kBackEdge{0.55f, 0.55f, 0.58f, 1.0f};

const char* const kSub[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};

// A digit 1–9 as a subscript.
std::string sub(int digit) { return kSub[digit % 10]; }

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// A rough width of text in DejaVu Sans, in pixels: the labels are centred or right-aligned
// with it, and a few pixels off is harmless.
double text_width(const std::string& text, double size) {
  std::size_t glyphs = 0;
  for (const unsigned char c : text) glyphs += (c & 0xC0) != 0x80;
  return 0.6 * size * static_cast<double>(glyphs);
}

Color shaded(Color c, float f) { return {c.r * f, c.g * f, c.b * f, c.a}; }

FilledPolygon rect(double x0, double y0, double x1, double y1, Color fill) {
  FilledPolygon p;
  p.points = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
  p.fill = fill;
  return p;
}

// The figure's page: world ↔ pixels through pixel_map (the view has the image's aspect, so
// no widening), and helpers that add items in pixel coordinates.
class Page {
 public:
  Page(Scene& scene, int width, int height) : scene_(scene), width_(width), height_(height) {}

  // Sets the view so that the world rectangle [wx0, wx1] × [wy0, wy1] lands on the pixel
  // rectangle [px0, px1] × [py0, py1] (py0 the top), with equal scales: the world box is
  // fitted into the pixel box and centred in it.
  void fit(double wx0, double wx1, double wy0, double wy1, double px0, double px1, double py0,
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
  double scale() const { return map_.scale; }
  Vec2 px(const Vec2& world) const { return map_.to_pixel(world); }
  Vec2 world(double x, double y) const {
    return Vec2((x - map_.x0) / map_.scale, (map_.y0 - y) / map_.scale);
  }

  void label(double x, double y, const std::string& text, double size, Color c = kFigureInk) {
    add(scene_, Label{x, y, text, size, c});
  }
  // Text centred on x, its baseline at y; or its right end at x.
  void label_centred(double x, double y, const std::string& text, double size) {
    label(x - 0.5 * text_width(text, size), y, text, size);
  }
  void label_right(double x, double y, const std::string& text, double size) {
    label(x - text_width(text, size), y, text, size);
  }
  void line_px(const Vec2& a, const Vec2& b, Color c, double width) {
    Polyline l;
    l.points = {world(a.x(), a.y()), world(b.x(), b.y())};
    l.color = c;
    l.width = width;
    add(scene_, std::move(l));
  }
  void rect_px(double x0, double y0, double x1, double y1, Color fill,
               Color outline = {0, 0, 0, 0}) {
    const Vec2 a = world(x0, y1), b = world(x1, y0);
    FilledPolygon p = rect(a.x(), a.y(), b.x(), b.y(), fill);
    p.outline = outline;
    p.outline_width = outline.a > 0 ? 1.0 : 0.0;
    add(scene_, std::move(p));
  }

 private:
  Scene& scene_;
  int width_, height_;
  PixelMap map_;
};

// Pixel layout of the 2-D figures (Figs. 2, 4): the square's left, top and side, scaled
// with the image height (1 at 720 pixels).
struct SquareLayout {
  double s = 1.0;  // pixel scale
  double left = 0, top = 0, side = 0;
  double legend_x = 0;
};

SquareLayout square_layout(int width, int height) {
  SquareLayout l;
  l.s = height / 720.0;
  l.left = 90 * l.s;
  l.top = 70 * l.s;
  l.side = std::min(height - 160 * l.s, width - 400 * l.s);
  l.legend_x = l.left + l.side + 30 * l.s;
  return l;
}

const std::array<std::pair<double, const char*>, 5> kTicks{
    {{0.0, "0"}, {0.5 * kPi, "π/2"}, {kPi, "π"}, {1.5 * kPi, "3π/2"}, {kTwoPi, "2π"}}};

// The frame of the square [0, 2π]², its ticks in radians and the axis names.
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

// Shaded cells of an (N, N) map: each run of equal nonzero values in one row of the array
// (fixed i1, consecutive i2: contiguous in memory, a vertical strip in the figure) is one
// rectangle, and a run that repeats exactly in the next row extends it. Every nonzero value
// is drawn (atlas_cell_color).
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

// The title line at the top, centred; a text too long for the image at 20 px (scaled) is
// set smaller so that it stays within the image, 10 px (scaled) from either side.
void title(Page& page, const SquareLayout& l, int width, const std::string& text) {
  const double room = width - 20 * l.s;
  const double size =
      std::min(20 * l.s, 20 * l.s * room / std::max(1.0, text_width(text, 20 * l.s)));
  page.label(std::max(10 * l.s, 0.5 * width - 0.5 * text_width(text, size)), 40 * l.s, text, size);
}

// The object and μ for a title: the spec, a points file by its name alone.
std::string object_text(const Curve& curve, double mu) {
  std::string spec = curve.spec();
  constexpr std::string_view kPoints = "points:";
  if (spec.rfind(kPoints, 0) == 0)
    spec = std::string(kPoints) +
           std::filesystem::path(spec.substr(kPoints.size())).filename().string();
  return spec + ", μ = " + format_double(mu);
}

// Fig. 2.
void two_finger_figure(AtlasFigure& fig, const Curve& curve, double mu, const Atlas& atlas,
                       const AtlasFigureOptions& opt) {
  Scene& scene = fig.scene;
  const SquareLayout l = square_layout(opt.width, opt.height);
  Page page(scene, opt.width, opt.height);
  page.fit(0, kTwoPi, 0, kTwoPi, l.left, l.left + l.side, l.top, l.top + l.side);
  const std::size_t n = atlas.shape[0];

  fig.cells_begin = scene.items.size();
  shade_cells(scene, 2, atlas, n);
  fig.cells_end = scene.items.size();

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
  const double size = 14 * l.s, row = 26 * l.s, sw = 30 * l.s;
  double y = l.top + 20 * l.s;
  page.rect_px(l.legend_x, y - 12 * l.s, l.legend_x + sw, y + 2 * l.s, kFcShade, kFigureInk);
  page.label(l.legend_x + sw + 10 * l.s, y, "force-closure (FC-region)", size);
  for (const FcCurve& c : fig.curves) {
    y += row;
    page.line_px(Vec2(l.legend_x, y - 5 * l.s), Vec2(l.legend_x + sw, y - 5 * l.s), c.color,
                 2.5 * l.s);
    page.label(l.legend_x + sw + 10 * l.s, y, c.legend, size);
  }
  y += 1.6 * row;
  page.label(l.legend_x, y, "C" + sub(2) + " is the torus: opposite", 0.9 * size);
  page.label(l.legend_x, y + 0.9 * row, "edges of the square are one.", 0.9 * size);
}

// Fig. 4.
void slice_figure(AtlasFigure& fig, const Curve& curve, double mu, double u3, const Atlas& atlas,
                  const AtlasFigureOptions& opt) {
  Scene& scene = fig.scene;
  const SquareLayout l = square_layout(opt.width, opt.height);
  Page page(scene, opt.width, opt.height);
  page.fit(0, kTwoPi, 0, kTwoPi, l.left, l.left + l.side, l.top, l.top + l.side);
  const std::size_t n = atlas.shape[0];

  fig.cells_begin = scene.items.size();
  shade_cells(scene, 3, atlas, n);
  fig.cells_end = scene.items.size();

  square_axes(page, scene, l, "u" + sub(1), "u" + sub(2));
  title(page, l, opt.width,
        "C" + sub(3) + " at u" + sub(3) + " = " + fmt(u3) + " — " + object_text(curve, mu));

  const double size = 14 * l.s, row = 26 * l.s, sw = 30 * l.s;
  const std::array<std::pair<std::uint8_t, std::string>, 5> entries{
      {{kPair12, "F" + sub(1) + sub(2) + ": fingers 1, 2 (FC-2)"},
       {kPair13, "F" + sub(1) + sub(3) + ": fingers 1, 3 (FC-2)"},
       {kPair23, "F" + sub(2) + sub(3) + ": fingers 2, 3 (FC-2)"},
       {kTriple, "F" + sub(1) + sub(2) + sub(3) + ": FC-3, no pair"},
       {kPair12 | kPair13, "two FC-2 sets (gait transition)"}}};
  double y = l.top + 20 * l.s;
  for (const auto& [value, text] : entries) {
    page.rect_px(l.legend_x, y - 12 * l.s, l.legend_x + sw, y + 2 * l.s, atlas_cell_color(3, value),
                 kFigureInk);
    page.label(l.legend_x + sw + 10 * l.s, y, text, size);
    y += row;
  }
  y += 0.6 * row;
  page.label(l.legend_x, y, "white: not force-closure, or", 0.9 * size);
  page.label(l.legend_x, y + 0.9 * row, "two contacts coincide", 0.9 * size);
}

// Fig. 6: the orthographic view. e points from the cube towards the viewer; right and up
// span the image plane.
struct Camera {
  Vec3 e, right, up;
  explicit Camera(double azimuth, double elevation) {
    const double ca = std::cos(azimuth), sa = std::sin(azimuth);
    const double ce = std::cos(elevation), se = std::sin(elevation);
    e = Vec3(ce * ca, ce * sa, se);
    right = Vec3(-sa, ca, 0);
    up = Vec3(-se * ca, -se * sa, ce);
  }
  Vec2 project(const Vec3& p) const { return Vec2(right.dot(p), up.dot(p)); }
};

const Camera& c3_camera() {
  static const Camera cam(-55.0 * kPi / 180.0, 24.0 * kPi / 180.0);
  return cam;
}

// Fig. 6's body: fits the view to the projected cube, draws its back edges, the voxels (their
// colours mixed with white by `lighten`, 0 for none), the front edges and the axis ticks.
// Sets fig.cells_begin, cells_end and subsample.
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

  // Visible faces: the normal's sign along each axis that faces the viewer.
  const std::array<int, 3> facing{cam.e.x() > 0 ? 1 : -1, cam.e.y() > 0 ? 1 : -1,
                                  cam.e.z() > 0 ? 1 : -1};
  const std::array<float, 3> light{0.80f, 0.64f, 1.0f};

  // Subsample: voxel a along an axis covers cells [a k, min((a + 1) k, N)) and takes the
  // value of the cell nearest its middle. Grow k until the faces fit the budget.
  struct Voxel {
    double depth;
    std::uint32_t a, b, c;
    std::uint8_t value, faces;  // faces: bit d set when the face along axis d is drawn
  };
  std::vector<Voxel> voxels;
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
    if (face_count <= opt.max_faces || m <= 8) break;
  }
  fig.subsample = static_cast<int>(k);

  // The cube's three back edges first: the voxels cover them.
  const double h = kTwoPi / static_cast<double>(n);
  auto edge = [&](std::size_t v) { return static_cast<double>(std::min(v * k, n)) * h; };
  const Vec3 back(facing[0] > 0 ? 0 : kTwoPi, facing[1] > 0 ? 0 : kTwoPi,
                  facing[2] > 0 ? 0 : kTwoPi);
  auto cube_edge = [&](const Vec3& p, const Vec3& q, Color c, double w) {
    Polyline e;
    e.points = {cam.project(p), cam.project(q)};
    e.color = c;
    e.width = w;
    add(scene, std::move(e));
  };
  for (int d = 0; d < 3; ++d) {
    Vec3 q = back;
    q[d] = kTwoPi - back[d];
    cube_edge(back, q, kBackEdge, 1.0 * l.s);
  }

  // Painter's order: for unit cubes of one grid seen orthographically, any two whose images
  // overlap are separated by a grid plane, and the one on the viewer's side has the
  // larger e · centre; so ascending depth draws back to front.
  std::sort(voxels.begin(), voxels.end(), [](const Voxel& p, const Voxel& q) {
    return p.depth < q.depth ||
           (p.depth == q.depth && std::tie(p.a, p.b, p.c) < std::tie(q.a, q.b, q.c));
  });
  fig.cells_begin = scene.items.size();
  scene.items.reserve(scene.items.size() + face_count + 64);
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
      if (lighten > 0) {
        f.fill.r += lighten * (1.0f - f.fill.r), f.fill.g += lighten * (1.0f - f.fill.g);
        f.fill.b += lighten * (1.0f - f.fill.b);
      }
      add(scene, std::move(f));
    }
  }
  fig.cells_end = scene.items.size();

  // The other nine edges on top.
  for (int c = 0; c < 8; ++c) {
    const Vec3 p(c & 1 ? kTwoPi : 0, c & 2 ? kTwoPi : 0, c & 4 ? kTwoPi : 0);
    for (int d = 0; d < 3; ++d) {
      if (p[d] != 0) continue;
      Vec3 q = p;
      q[d] = kTwoPi;
      if (p == back || q == back) continue;
      cube_edge(p, q, kFigureInk, 1.3 * l.s);
    }
  }

  // Axis ticks along three front edges: u1 and u2 along the bottom edges nearest the
  // viewer, u3 up the front vertical edge on the left.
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

void volume_figure(AtlasFigure& fig, const Curve& curve, double mu, const Atlas& atlas,
                   const AtlasFigureOptions& opt) {
  const SquareLayout l = square_layout(opt.width, opt.height);
  Page page(fig.scene, opt.width, opt.height);
  volume_body(fig, page, l, atlas, opt, 0.0f);
  const std::size_t n = atlas.shape[0];
  const int k = fig.subsample;
  title(page, l, opt.width, "FC-2 contact regions in C" + sub(3) + " — " + object_text(curve, mu));
  const double size = 14 * l.s, row = 26 * l.s, sw = 30 * l.s;
  const std::array<std::pair<std::uint8_t, std::string>, 4> entries{
      {{kPair12, "F" + sub(1) + sub(2) + ": fingers 1, 2"},
       {kPair13, "F" + sub(1) + sub(3) + ": fingers 1, 3"},
       {kPair23, "F" + sub(2) + sub(3) + ": fingers 2, 3"},
       {kPair12 | kPair13, "two FC-2 sets (gait transition)"}}};
  double y = l.top + 20 * l.s;
  for (const auto& [value, text] : entries) {
    page.rect_px(l.legend_x, y - 12 * l.s, l.legend_x + sw, y + 2 * l.s, atlas_cell_color(3, value),
                 kFigureInk);
    page.label(l.legend_x + sw + 10 * l.s, y, text, size);
    y += row;
  }
  y += 0.6 * row;
  page.label(l.legend_x, y,
             k == 1 ? "every cell drawn" : "one cell in " + std::to_string(k) + " along each axis",
             0.9 * size);
  page.label(l.legend_x, y + 0.9 * row, "N = " + std::to_string(n) + ", FC-3 cells not shown",
             0.9 * size);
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

Vec2 cell_centre_world(int i1, int i2, int n) {
  return Vec2(atlas_cell_u(i1, n), atlas_cell_u(i2, n));
}

Color atlas_cell_color(int fingers, std::uint8_t value) {
  if (value == 0) return {0, 0, 0, 0};
  if (fingers == 2) return kFcShade;
  if (std::popcount(static_cast<unsigned>(value & 7)) >= 2) return kRegionGait;
  switch (value) {
    case kPair12:
      return kRegionF12;
    case kPair13:
      return kRegionF13;
    case kPair23:
      return kRegionF23;
    case kTriple:
      return kRegionF123;
    default:
      return {0, 0, 0, 0};
  }
}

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

AtlasFigure atlas_figure(const Curve& curve, double mu, const AtlasRequest& request,
                         const Atlas& atlas, const AtlasFigureOptions& options) {
  if (options.width < 320 || options.height < 240)
    throw std::invalid_argument("atlas_figure: image " + std::to_string(options.width) + "x" +
                                std::to_string(options.height) + " is smaller than 320x240");
  const std::size_t n = static_cast<std::size_t>(request.res);
  const bool volume = request.fingers == 3 && !request.slice_u3;
  const std::size_t dims = volume ? 3 : 2;
  std::size_t cells = 1;
  for (std::size_t d = 0; d < dims; ++d) cells *= n;
  if ((request.fingers != 2 && request.fingers != 3) || request.res < 1 ||
      atlas.shape != std::vector<std::size_t>(dims, n) || atlas.cells.size() != cells)
    throw std::invalid_argument("atlas_figure: the atlas's shape does not fit the request");

  AtlasFigure fig;
  fig.width = options.width;
  fig.height = options.height;
  fig.scene.background = kAtlasBackground;
  if (request.fingers == 2) {
    two_finger_figure(fig, curve, mu, atlas, options);
  } else if (request.slice_u3) {
    slice_figure(fig, curve, mu, *request.slice_u3, atlas, options);
  } else {
    volume_figure(fig, curve, mu, atlas, options);
  }
  return fig;
}

Vec2 c3_project(const Vec3& u) { return c3_camera().project(u); }

namespace {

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

}  // namespace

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

CspaceFigure cspace_figure(const Curve& curve, double mu,
                           const std::vector<sim::TrajectoryRow>& rows, const CspaceOptions& opt) {
  if (opt.width < 320 || opt.height < 240)
    throw std::invalid_argument("cspace_figure: image " + std::to_string(opt.width) + "x" +
                                std::to_string(opt.height) + " is smaller than 320x240");
  if (rows.empty()) throw std::invalid_argument("cspace_figure: no rows");
  for (const sim::TrajectoryRow& r : rows) {
    if (r.contacts.size() != 3)
      throw std::invalid_argument("cspace_figure: a row does not have 3 contacts");
    for (const sim::Contact& c : r.contacts)
      if (c.touching && !std::isfinite(c.u))
        throw std::invalid_argument("cspace_figure: a touching contact's u is not finite");
  }
  AtlasRequest req;
  req.fingers = 3;
  req.res = opt.res;
  const Atlas atlas = compute_atlas(curve, mu, req);

  CspaceFigure out;
  AtlasFigure& fig = out.figure;
  fig.width = opt.width;
  fig.height = opt.height;
  fig.scene.background = kAtlasBackground;
  Scene& scene = fig.scene;
  const SquareLayout l = square_layout(opt.width, opt.height);
  Page page(scene, opt.width, opt.height);
  AtlasFigureOptions aopt;
  aopt.width = opt.width;
  aopt.height = opt.height;
  aopt.max_faces = opt.max_faces;
  volume_body(fig, page, l, atlas, aopt, std::clamp(opt.lighten, 0.0f, 1.0f));

  // The points of the rows, with the held u of fingers out of touch.
  std::array<double, 3> held{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < 3; ++i)
    for (const sim::TrajectoryRow& r : rows)
      if (r.contacts[i].touching) {
        held[i] = wrap_parameter(r.contacts[i].u);
        break;
      }
  const double line_w = 3.0 * l.s, dash_w = 2.2 * l.s, marker_r = 3.2 * l.s / page.scale();
  const double dash = 7.0 * l.s / page.scale(), gap = 5.0 * l.s / page.scale();  // world
  CspacePiece cur;
  bool open = false;
  auto flush = [&] {
    if (open && cur.points.size() >= 2) {
      Polyline p;
      p.points.reserve(cur.points.size());
      for (const Vec3& q : cur.points) p.points.push_back(c3_project(q));
      p.color = path_color(cur.touching);
      p.width = line_w;
      cur.item = scene.items.size();
      add(scene, std::move(p));
      out.pieces.push_back(std::move(cur));
    }
    cur = CspacePiece{};
    open = false;
  };
  std::vector<CspaceJump> jumps;
  std::vector<std::vector<std::pair<Vec3, Vec3>>> jump_pieces;
  Vec3 prev(held[0], held[1], held[2]);
  unsigned prev_mask = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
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
        if (r > 0 && ((!was && step > 1e-9) || (was && step > opt.jump_threshold)))
          jumped = static_cast<int>(i);
        held[i] = u;
      }
      p[static_cast<int>(i)] = held[i];
    }
    if (r > 0) {
      const Vec3 d(angle_step(prev[0], p[0]), angle_step(prev[1], p[1]), angle_step(prev[2], p[2]));
      if (jumped >= 0) {
        flush();
        CspaceJump j;
        j.finger = jumped;
        j.row = r;
        j.from = prev;
        j.to = p;
        jumps.push_back(j);
        jump_pieces.push_back(wrapped_pieces(prev, d));
      } else if (d.squaredNorm() > 0) {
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

  // The jumps over the solid path: dashes, then the markers.
  for (std::size_t k = 0; k < jumps.size(); ++k) {
    CspaceJump& j = jumps[k];
    for (const auto& [a, b] : jump_pieces[k]) {
      const Vec2 pa = c3_project(a), pb = c3_project(b);
      const double len = (pb - pa).norm();
      for (double s = 0; s < len; s += dash + gap) {
        const double e = std::min(len, s + dash);
        Polyline seg;
        seg.points = {pa + (s / len) * (pb - pa), pa + (e / len) * (pb - pa)};
        seg.color = kJumpColor;
        seg.width = dash_w;
        j.dashes.push_back(scene.items.size());
        add(scene, std::move(seg));
      }
    }
    j.markers[0] = scene.items.size();
    add(scene, Disk{c3_project(j.from), marker_r, Color{1, 1, 1, 1}, kJumpColor, 2.0 * l.s});
    j.markers[1] = scene.items.size();
    add(scene, Disk{c3_project(j.to), marker_r, kJumpColor, kJumpColor, 1.0 * l.s});
  }
  out.jumps = std::move(jumps);

  // Start and end of the run.
  {
    Vec3 first;
    for (int i = 0; i < 3; ++i) first[i] = 0;
    if (!out.pieces.empty()) first = out.pieces.front().points.front();
    const Vec2 s0 = page.px(c3_project(first)), s1 = page.px(c3_project(prev));
    add(scene, Disk{c3_project(first), 1.2 * marker_r, Color{1, 1, 1, 1}, kFigureInk, 2.0 * l.s});
    add(scene, Disk{c3_project(prev), 1.2 * marker_r, kFigureInk, kFigureInk, 1.0 * l.s});
    page.label(s0.x() + 9 * l.s, s0.y() - 6 * l.s, "start", 13 * l.s);
    page.label(s1.x() + 9 * l.s, s1.y() - 6 * l.s, "end", 13 * l.s);
  }

  title(page, l, opt.width,
        "Contact trajectory in C" + sub(3) + " over the FC-2 regions — " + object_text(curve, mu));
  // Legend: the path's kinds present, then the regions.
  const double size = 14 * l.s, row = 26 * l.s, sw = 30 * l.s;
  double y = l.top + 20 * l.s;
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
    page.line_px(Vec2(l.legend_x, y - 5 * l.s), Vec2(l.legend_x + sw, y - 5 * l.s), path_color(m),
                 line_w);
    page.label(l.legend_x + sw + 10 * l.s, y, text, size);
    y += row;
  }
  if (!out.jumps.empty()) {
    for (int d = 0; d < 3; ++d) {
      const double x = l.legend_x + d * 11 * l.s;
      page.line_px(Vec2(x, y - 5 * l.s), Vec2(x + 7 * l.s, y - 5 * l.s), kJumpColor, dash_w);
    }
    page.label(l.legend_x + sw + 10 * l.s, y, "gait: a finger moves", size);
    y += row;
    const Vec2 w0 = page.world(l.legend_x + 8 * l.s, y - 5 * l.s);
    const Vec2 w1 = page.world(l.legend_x + 24 * l.s, y - 5 * l.s);
    add(scene, Disk{w0, marker_r, Color{1, 1, 1, 1}, kJumpColor, 2.0 * l.s});
    add(scene, Disk{w1, marker_r, kJumpColor, kJumpColor, 1.0 * l.s});
    page.label(l.legend_x + sw + 10 * l.s, y, "lift ○, new contact ●", size);
    y += row;
  }
  y += 0.4 * row;
  const std::array<std::pair<std::uint8_t, std::string>, 4> entries{
      {{kPair12, "F" + sub(1) + sub(2) + ": fingers 1, 2"},
       {kPair13, "F" + sub(1) + sub(3) + ": fingers 1, 3"},
       {kPair23, "F" + sub(2) + sub(3) + ": fingers 2, 3"},
       {kPair12 | kPair13, "two FC-2 sets (gait transition)"}}};
  const float lt = std::clamp(opt.lighten, 0.0f, 1.0f);
  for (const auto& [value, text] : entries) {
    Color c = atlas_cell_color(3, value);
    c.r += lt * (1 - c.r), c.g += lt * (1 - c.g), c.b += lt * (1 - c.b);
    page.rect_px(l.legend_x, y - 12 * l.s, l.legend_x + sw, y + 2 * l.s, c, kFigureInk);
    page.label(l.legend_x + sw + 10 * l.s, y, text, size);
    y += row;
  }
  y += 0.6 * row;
  page.label(l.legend_x, y, "u mod 2π; the path breaks where", 0.9 * size);
  page.label(l.legend_x, y + 0.9 * row, "it wraps round the torus", 0.9 * size);
  page.label(l.legend_x, y + 1.8 * row,
             "N = " + std::to_string(opt.res) +
                 (fig.subsample == 1 ? "" : ", one cell in " + std::to_string(fig.subsample)),
             0.9 * size);
  y += 3.2 * row;
  cspace_insets(out, page, l, opt, y, line_w);
  return out;
}

}  // namespace fingergait::render
