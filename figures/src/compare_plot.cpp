// The compare plot (compare_plot.h).
#include "fingergait/figures/compare_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/record/trajectory_csv.h"

namespace fingergait::figures {

using render::Color;
using render::FilledPolygon;
using render::Label;
using render::Polyline;
using render::Scene;
using render::View;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Color kInk{0.15f, 0.15f, 0.15f, 1.0f};
const Color kFrame{0.55f, 0.55f, 0.55f, 1.0f};
const Color kShade{0.92f, 0.93f, 0.95f, 1.0f};
const Color kPart{0.85f, 0.1f, 0.1f, 1.0f};
// Per finger: a dark colour for a, and the same lightened for b.
const Color kFinger[] = {{0.12f, 0.35f, 0.75f, 1.0f}, {0.85f, 0.45f, 0.05f, 1.0f},
                         {0.15f, 0.6f, 0.25f, 1.0f},  {0.6f, 0.2f, 0.65f, 1.0f},
                         {0.5f, 0.45f, 0.1f, 1.0f},   {0.2f, 0.55f, 0.6f, 1.0f}};

Color light(const Color& c) {
  return Color{0.45f * c.r + 0.55f, 0.45f * c.g + 0.55f, 0.45f * c.b + 0.55f, 1.0f};
}

// Text is laid out at 0.6 em per glyph (DejaVu Sans, mixed text).
double text_width(const std::string& text, double size) {
  std::size_t glyphs = 0;
  for (const unsigned char c : text) glyphs += (c & 0xC0) != 0x80;
  return 0.6 * size * static_cast<double>(glyphs);
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// An item in place (emplace with the type named: GCC 12 then sees every member set).
template <class T>
void add(Scene& scene, T&& item) {
  scene.items.emplace_back(std::in_place_type<std::decay_t<T>>, std::forward<T>(item));
}

// Pixels (x right, y down) into the scene's world (pixels, y up).
class Canvas {
 public:
  Canvas(Scene& scene, int width, int height) : scene_(scene), height_(height) {
    scene_.view = View{0.0, static_cast<double>(width), 0.0, static_cast<double>(height)};
  }
  Vec2 at(double x, double y) const { return Vec2(x, height_ - y); }
  void text(double x, double y, const std::string& s, double size, Color c = kInk) {
    add(scene_, Label{x, y, s, size, c});
  }
  void rect(double x0, double y0, double x1, double y1, Color fill) {
    FilledPolygon r;
    r.points = {at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)};
    r.fill = fill;
    add(scene_, std::move(r));
  }
  void frame(double x0, double y0, double x1, double y1) {
    Polyline l;
    l.points = {at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)};
    l.color = kFrame;
    l.closed = true;
    add(scene_, std::move(l));
  }
  void line(std::vector<Vec2> pts_px, Color c, double width) {
    if (pts_px.size() < 2) return;
    for (Vec2& p : pts_px) p = at(p.x(), p.y());
    Polyline l;
    l.points = std::move(pts_px);
    l.color = c;
    l.width = width;
    add(scene_, std::move(l));
  }

 private:
  Scene& scene_;
  double height_;
};

// One curve of a panel: points (t, value), broken into runs.
using Runs = std::vector<std::vector<Vec2>>;

struct Series {
  Runs a, b, diff;  // diff: (t, a − b)
  Color color;
};

// The runs of column j of a table: consecutive rows with a value (a u is empty out of
// contact); a run also ends at a phase boundary of a gait whose rows jump.
Runs runs_of(const record::TrajectoryTable& t, std::size_t j, double scale) {
  Runs out;
  bool open = false;
  for (const std::vector<record::Cell>& row : t.rows) {
    if (row[j].text.empty()) {
      open = false;
      continue;
    }
    if (!open) out.emplace_back();
    open = true;
    out.back().emplace_back(row[0].value, scale * row[j].value);
  }
  return out;
}

// a − b at a's row times, b interpolated; a u difference taken the short way round 2π.
Runs difference_of(const record::TrajectoryTable& a, const record::TrajectoryTable& b,
                   std::size_t j, double scale, bool angle) {
  Runs out;
  bool open = false;
  for (const std::vector<record::Cell>& row : a.rows) {
    std::optional<double> d;
    if (!row[j].text.empty()) {
      try {
        double v = row[j].value - record::interpolate_at(b, j, row[0].value);
        if (angle) v = std::remainder(v, kTwoPi);
        if (std::isfinite(v)) d = scale * v;
      } catch (const std::invalid_argument&) {
        // A time in no segment of b (or b has no u there): nothing to compare.
      }
    }
    if (!d) {
      open = false;
      continue;
    }
    if (!open) out.emplace_back();
    open = true;
    out.back().emplace_back(row[0].value, *d);
  }
  return out;
}

void extend(const Runs& runs, double& lo, double& hi) {
  for (const auto& r : runs)
    for (const Vec2& p : r) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
}

void check_plottable(const record::TrajectoryTable& a, const record::TrajectoryTable& b,
                     const ComparePlotOptions& options) {
  const int W = options.width, H = options.height;
  if (W < 400 || W > 8192 || H < 300 || H > 8192)
    throw std::invalid_argument("compare_plot: size out of range");
  if (a.fingers != b.fingers || a.columns != b.columns)
    throw std::invalid_argument("compare_plot: the trajectories are of different hands");
  for (const record::TrajectoryTable* t : {&a, &b}) {
    if (t->rows.empty()) throw InputError(t->source + ": no rows to plot");
    for (const std::vector<record::Cell>& row : t->rows)
      for (std::size_t j = 0; j < row.size(); ++j)
        if (std::isfinite(row[j].value) && std::abs(row[j].value) > 1e100)  // μ* may be ∞
          throw InputError(t->source + ": the row at t = " + row[0].text + " holds " +
                           t->columns[j] + " = " + row[j].text +
                           ", a magnitude beyond what a plot can scale (1e100)");
  }
}

// The plot's layout in pixels: the panels' area left … right, top … bottom, t0 … t1 across
// it; three panels one above the other, each a share of the height, gap apart.
struct PlotArea {
  double s;  // text and margins scale with the image
  double left, right, top, bottom;
  double t0, t1;
  double gap, share;
  double text, small;  // text sizes
  double x_of(double t) const { return left + (right - left) * (t - t0) / (t1 - t0); }
};

PlotArea plot_area(const record::TrajectoryTable& a, const record::TrajectoryTable& b, int W,
                   int H) {
  const double s = std::min(W / 1200.0, H / 900.0);
  const double top = 70 * s, bottom = H - 50 * s, gap = 18 * s;
  const double t0 = std::min(a.rows.front()[0].value, b.rows.front()[0].value);
  return PlotArea{.s = s,
                  .left = 110 * s,
                  .right = W - 150 * s,
                  .top = top,
                  .bottom = bottom,
                  .t0 = t0,
                  .t1 = std::max({a.rows.back()[0].value, b.rows.back()[0].value, t0 + 1e-9}),
                  .gap = gap,
                  .share = (bottom - top - 2 * gap) / 3.0,
                  .text = 15 * s,
                  .small = 12.5 * s};
}

// A panel: one quantity's curves, with their differences in a strip under them.
struct Panel {
  std::string name, unit;
  std::vector<Series> series;
};

// The curves of column `name` in a and b, scaled, and their difference.
Series series_of(const record::TrajectoryTable& a, const record::TrajectoryTable& b,
                 const std::string& name, double scale, bool angle, Color color) {
  const std::size_t j = a.column(name);
  return {runs_of(a, j, scale), runs_of(b, j, scale), difference_of(a, b, j, scale, angle), color};
}

// The panels: θ in degrees, each u_i, ε.
std::vector<Panel> compare_panels(const record::TrajectoryTable& a,
                                  const record::TrajectoryTable& b) {
  const double deg = 1.0 / kDeg;
  std::vector<Panel> panels(3);
  panels[0] = {"θ", "°", {}};
  panels[1] = {"u", "rad", {}};
  panels[2] = {"ε", "", {}};
  panels[0].series.push_back(series_of(a, b, "theta", deg, false, kFinger[0]));
  for (int f = 0; f < a.fingers; ++f)
    panels[1].series.push_back(
        series_of(a, b, "u" + std::to_string(f + 1), 1.0, true,
                  kFinger[static_cast<std::size_t>(f) % std::size(kFinger)]));
  panels[2].series.push_back(series_of(a, b, "epsilon", 1.0, false, kInk));
  return panels;
}

// Panel p's rows of pixels: its curves' box y0 … y_mid (0.68 of its share), its difference
// strip from y_mid + 4 s to y1, that strip's zero line at strip_mid.
struct PanelBox {
  double y0, y_mid, y1, strip_mid;
};

PanelBox panel_box(const PlotArea& g, std::size_t p) {
  const double y0 = g.top + p * (g.share + g.gap), y_mid = y0 + 0.68 * g.share, y1 = y0 + g.share;
  return {y0, y_mid, y1, 0.5 * (y_mid + 4 * g.s + y1)};
}

// a's phases, shaded alternately.
void shade_phases(Canvas& canvas, const PlotArea& g, const record::TrajectoryTable& a,
                  const PanelBox& box) {
  std::size_t first = 0;
  int phase_index = 0;
  for (std::size_t r = 1; r <= a.rows.size(); ++r) {
    if (r < a.rows.size() && a.rows[r][1].text == a.rows[first][1].text) continue;
    if (phase_index % 2 == 1)
      canvas.rect(g.x_of(a.rows[first][0].value), box.y0, g.x_of(a.rows[r - 1][0].value), box.y1,
                  kShade);
    ++phase_index;
    first = r;
  }
}

// The value range of a panel's curves and of its difference.
struct PanelRange {
  double lo, hi;            // the curves' axis: their values, widened and padded
  double data_lo, data_hi;  // the curves' values
  double dmax;              // the largest |a − b|
  double dscale;            // the difference at the strip's edge
};

PanelRange panel_range(const Panel& panel) {
  double lo = kInf, hi = -kInf, dlo = 0.0, dhi = 0.0;
  for (const Series& se : panel.series) {
    extend(se.a, lo, hi);
    extend(se.b, lo, hi);
    extend(se.diff, dlo, dhi);
  }
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;
  const double data_lo = lo, data_hi = hi;
  if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
  const double pad = 0.06 * (hi - lo);
  lo -= pad;
  hi += pad;
  const double dmax = std::max(std::abs(dlo), std::abs(dhi));
  return {lo, hi, data_lo, data_hi, dmax, dmax > 0.0 ? dmax * 1.1 : 1.0};
}

// Each run of points (t, value) as a line, the value placed by map.
template <class Map>
void draw_runs(Canvas& canvas, const PlotArea& g, const Runs& runs, const Map& map, Color c,
               double width) {
  for (const auto& run : runs) {
    std::vector<Vec2> pts;
    pts.reserve(run.size());
    for (const Vec2& q : run) pts.emplace_back(g.x_of(q.x()), map(q.y()));
    canvas.line(std::move(pts), c, width);
  }
}

// A panel's curves, b under a, its differences in the strip, and the two boxes.
void draw_panel_curves(Canvas& canvas, const PlotArea& g, const Panel& panel, const PanelBox& box,
                       const PanelRange& range) {
  const double s = g.s;
  const auto y_of = [&](double v) {
    return box.y_mid - (box.y_mid - box.y0 - 6 * s) * (v - range.lo) / (range.hi - range.lo);
  };
  const auto dy_of = [&](double v) {
    return box.strip_mid - 0.45 * (box.y1 - box.y_mid - 4 * s) * v / range.dscale;
  };
  for (const Series& se : panel.series) draw_runs(canvas, g, se.b, y_of, light(se.color), 4.0 * s);
  for (const Series& se : panel.series) draw_runs(canvas, g, se.a, y_of, se.color, 1.4 * s);
  canvas.line({Vec2(g.left, box.strip_mid), Vec2(g.right, box.strip_mid)}, kFrame, 1.0);
  for (const Series& se : panel.series) draw_runs(canvas, g, se.diff, dy_of, se.color, 1.2 * s);
  canvas.frame(g.left, box.y0, g.right, box.y_mid);
  canvas.frame(g.left, box.y_mid + 4 * s, g.right, box.y1);
}

// A panel's labels: the quantity, its range; the strip's scale; the u_i's colours.
void label_panel(Canvas& canvas, const PlotArea& g, const Panel& panel, const PanelBox& box,
                 const PanelRange& range) {
  const double s = g.s, left = g.left, right = g.right;
  const std::string unit = panel.unit.empty() ? "" : " (" + panel.unit + ")";
  canvas.text(left - 100 * s, box.y0 + 0.35 * g.share, panel.name + unit, g.text);
  canvas.text(left - 100 * s, box.y0 + 14 * s, number(range.data_hi), g.small, kFrame);
  canvas.text(left - 100 * s, box.y_mid - 4 * s, number(range.data_lo), g.small, kFrame);
  canvas.text(left - 100 * s, box.strip_mid + 5 * s, "a − b", g.small);
  canvas.text(right + 8 * s, box.strip_mid + 5 * s, "±" + number(range.dscale), g.small, kFrame);
  if (panel.series.size() > 1)
    for (std::size_t k = 0; k < panel.series.size(); ++k)
      canvas.text(right + 8 * s, box.y0 + (16 + 18 * k) * s, "u" + std::to_string(k + 1), g.small,
                  panel.series[k].color);
}

// The time axis: ticks under the last panel.
void draw_time_axis(Canvas& canvas, const PlotArea& g) {
  const double s = g.s, t0 = g.t0, t1 = g.t1;
  const double step = std::pow(10.0, std::floor(std::log10((t1 - t0) / 4.0)));
  const double nice = (t1 - t0) / step > 20 ? 5 * step : (t1 - t0) / step > 8 ? 2 * step : step;
  for (double t = std::ceil(t0 / nice) * nice; t <= t1 + 1e-12; t += nice) {
    canvas.line({Vec2(g.x_of(t), g.bottom), Vec2(g.x_of(t), g.bottom + 6 * s)}, kFrame, 1.0);
    const std::string tick = number(t);
    canvas.text(g.x_of(t) - 0.5 * text_width(tick, g.small), g.bottom + 22 * s, tick, g.small);
  }
  canvas.text(g.right + 8 * s, g.bottom + 22 * s, "t (s)", g.small);
}

// The mark where the trajectories part, if they do.
void mark_first_difference(Canvas& canvas, const PlotArea& g,
                           const record::Comparison& comparison) {
  if (!comparison.first_difference) return;
  const double s = g.s;
  const double x = g.x_of(comparison.first_difference->t);
  canvas.line({Vec2(x, g.top), Vec2(x, g.bottom)}, kPart, 1.5 * s);
  const std::string what = "part: " + (comparison.first_difference->missing_row
                                           ? std::string("one ends")
                                           : comparison.first_difference->column_name);
  canvas.text(std::min(x + 6 * s, g.right - text_width(what, g.small)), g.top - 8 * s, what,
              g.small, kPart);
}

}  // namespace

ComparePlot compare_plot(const record::TrajectoryTable& a, const record::TrajectoryTable& b,
                         const record::Comparison& comparison, const std::string& label_a,
                         const std::string& label_b, const ComparePlotOptions& options) {
  check_plottable(a, b, options);
  const int W = options.width, H = options.height;
  ComparePlot plot;
  plot.width = W;
  plot.height = H;
  Canvas canvas(plot.scene, W, H);
  const PlotArea g = plot_area(a, b, W, H);
  const std::vector<Panel> panels = compare_panels(a, b);

  const double s = g.s;
  canvas.text(g.left, 32 * s,
              "fingergait compare: " + label_a + " (a, dark) against " + label_b + " (b, light)",
              std::min(18 * s, (W - g.left - 10 * s) / (0.6 * 80)));
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const PanelBox box = panel_box(g, p);
    shade_phases(canvas, g, a, box);
    const PanelRange range = panel_range(panels[p]);
    plot.largest_difference.push_back(range.dmax);
    draw_panel_curves(canvas, g, panels[p], box, range);
    label_panel(canvas, g, panels[p], box, range);
  }
  draw_time_axis(canvas, g);
  mark_first_difference(canvas, g, comparison);
  return plot;
}

}  // namespace fingergait::figures
