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

}  // namespace

ComparePlot compare_plot(const record::TrajectoryTable& a, const record::TrajectoryTable& b,
                         const record::Comparison& comparison, const std::string& label_a,
                         const std::string& label_b, const ComparePlotOptions& options) {
  const int W = options.width, H = options.height;
  if (W < 400 || W > 8192 || H < 300 || H > 8192)
    throw std::invalid_argument("compare_plot: size out of range");
  if (a.fingers != b.fingers || a.columns != b.columns)
    throw std::invalid_argument("compare_plot: the trajectories are of different hands");
  if (a.rows.empty() || b.rows.empty())
    throw std::invalid_argument("compare_plot: a trajectory without rows");

  ComparePlot plot;
  plot.width = W;
  plot.height = H;
  Canvas canvas(plot.scene, W, H);
  const double s = std::min(W / 1200.0, H / 900.0);  // text and margins scale with the image
  const double left = 110 * s, right = W - 150 * s, top = 70 * s, bottom = H - 50 * s;
  const double t0 = std::min(a.rows.front()[0].value, b.rows.front()[0].value);
  const double t1 = std::max({a.rows.back()[0].value, b.rows.back()[0].value, t0 + 1e-9});
  const auto x_of = [&](double t) { return left + (right - left) * (t - t0) / (t1 - t0); };

  // The panels: θ in degrees, each u_i, ε.
  const double deg = 1.0 / kDeg;
  struct Panel {
    std::string name, unit;
    std::vector<Series> series;
  };
  std::vector<Panel> panels(3);
  panels[0] = {"θ", "°", {}};
  panels[1] = {"u", "rad", {}};
  panels[2] = {"ε", "", {}};
  {
    const std::size_t j = a.column("theta");
    panels[0].series.push_back(
        {runs_of(a, j, deg), runs_of(b, j, deg), difference_of(a, b, j, deg, false), kFinger[0]});
  }
  for (int f = 0; f < a.fingers; ++f) {
    const std::size_t j = a.column("u" + std::to_string(f + 1));
    panels[1].series.push_back({runs_of(a, j, 1.0), runs_of(b, j, 1.0),
                                difference_of(a, b, j, 1.0, true),
                                kFinger[static_cast<std::size_t>(f) % std::size(kFinger)]});
  }
  {
    const std::size_t j = a.column("epsilon");
    panels[2].series.push_back(
        {runs_of(a, j, 1.0), runs_of(b, j, 1.0), difference_of(a, b, j, 1.0, false), kInk});
  }

  // Each panel takes a share of the height: its curves (0.7), its difference strip (0.3).
  const double gap = 18 * s, share = (bottom - top - 2 * gap) / 3.0;
  const double text = 15 * s, small = 12.5 * s;
  canvas.text(left, 32 * s,
              "fingergait compare: " + label_a + " (a, dark) against " + label_b + " (b, light)",
              std::min(18 * s, (W - left - 10 * s) / (0.6 * 80)));
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    const double y0 = top + p * (share + gap), y_mid = y0 + 0.68 * share, y1 = y0 + share;
    // a's phases, shaded alternately.
    std::size_t first = 0;
    int phase_index = 0;
    for (std::size_t r = 1; r <= a.rows.size(); ++r) {
      if (r < a.rows.size() && a.rows[r][1].text == a.rows[first][1].text) continue;
      if (phase_index % 2 == 1)
        canvas.rect(x_of(a.rows[first][0].value), y0, x_of(a.rows[r - 1][0].value), y1, kShade);
      ++phase_index;
      first = r;
    }
    // The value range of the curves and of the difference.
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
    plot.largest_difference.push_back(dmax);
    const double dscale = dmax > 0.0 ? dmax * 1.1 : 1.0;
    const auto y_of = [&](double v) { return y_mid - (y_mid - y0 - 6 * s) * (v - lo) / (hi - lo); };
    const double strip_mid = 0.5 * (y_mid + 4 * s + y1);
    const auto dy_of = [&](double v) {
      return strip_mid - 0.45 * (y1 - y_mid - 4 * s) * v / dscale;
    };
    const auto draw = [&](const Runs& runs, const auto& map, Color c, double width) {
      for (const auto& run : runs) {
        std::vector<Vec2> pts;
        pts.reserve(run.size());
        for (const Vec2& q : run) pts.emplace_back(x_of(q.x()), map(q.y()));
        canvas.line(std::move(pts), c, width);
      }
    };
    for (const Series& se : panel.series) draw(se.b, y_of, light(se.color), 4.0 * s);
    for (const Series& se : panel.series) draw(se.a, y_of, se.color, 1.4 * s);
    canvas.line({Vec2(left, strip_mid), Vec2(right, strip_mid)}, kFrame, 1.0);
    for (const Series& se : panel.series) draw(se.diff, dy_of, se.color, 1.2 * s);
    canvas.frame(left, y0, right, y_mid);
    canvas.frame(left, y_mid + 4 * s, right, y1);
    // Labels: the quantity, its range; the strip's scale.
    const std::string unit = panel.unit.empty() ? "" : " (" + panel.unit + ")";
    canvas.text(left - 100 * s, y0 + 0.35 * share, panel.name + unit, text);
    canvas.text(left - 100 * s, y0 + 14 * s, number(data_hi), small, kFrame);
    canvas.text(left - 100 * s, y_mid - 4 * s, number(data_lo), small, kFrame);
    canvas.text(left - 100 * s, strip_mid + 5 * s, "a − b", small);
    canvas.text(right + 8 * s, strip_mid + 5 * s, "±" + number(dscale), small, kFrame);
    if (panel.series.size() > 1)
      for (std::size_t k = 0; k < panel.series.size(); ++k)
        canvas.text(right + 8 * s, y0 + (16 + 18 * k) * s, "u" + std::to_string(k + 1), small,
                    panel.series[k].color);
  }
  // The time axis: ticks under the last panel, and the mark where the trajectories part.
  const double step = std::pow(10.0, std::floor(std::log10((t1 - t0) / 4.0)));
  const double nice = (t1 - t0) / step > 20 ? 5 * step : (t1 - t0) / step > 8 ? 2 * step : step;
  for (double t = std::ceil(t0 / nice) * nice; t <= t1 + 1e-12; t += nice) {
    canvas.line({Vec2(x_of(t), bottom), Vec2(x_of(t), bottom + 6 * s)}, kFrame, 1.0);
    const std::string tick = number(t);
    canvas.text(x_of(t) - 0.5 * text_width(tick, small), bottom + 22 * s, tick, small);
  }
  canvas.text(right + 8 * s, bottom + 22 * s, "t (s)", small);
  if (comparison.first_difference) {
    const double x = x_of(comparison.first_difference->t);
    canvas.line({Vec2(x, top), Vec2(x, bottom)}, kPart, 1.5 * s);
    const std::string what = "part: " + (comparison.first_difference->missing_row
                                             ? std::string("one ends")
                                             : comparison.first_difference->column_name);
    canvas.text(std::min(x + 6 * s, right - text_width(what, small)), top - 8 * s, what, small,
                kPart);
  }
  return plot;
}

}  // namespace fingergait::figures
