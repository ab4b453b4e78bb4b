// Tests the C-space figures (Figs. 2, 4, 6): cells, FC-curves (eq. 6.1), pixels against the atlas.
#include "fingergait/render/atlas_figure.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/atlas.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/fc_surface.h"
#include "fingergait/render/png_writer.h"
#include "fingergait/render/renderer.h"

namespace fingergait::render {
namespace {

constexpr double kPi = kTwoPi / 2;

struct Case {
  std::shared_ptr<const Curve> curve;
  double mu;
  AtlasRequest request;
  Atlas atlas;
};

Case make_case(const std::string& spec, double mu, int fingers, int res,
               std::optional<double> slice = {}) {
  Case c{parse_object_spec(spec), mu, {}, {}};
  c.request.fingers = fingers;
  c.request.res = res;
  c.request.slice_u3 = slice;
  c.atlas = compute_atlas(*c.curve, mu, c.request);
  return c;
}

bool same_color(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

// The atlas value whose cell colour is c (fingers 2 or 3), or -1.
int value_of_color(int fingers, const Color& c) {
  for (int v = 1; v < 16; ++v)
    if (same_color(atlas_cell_color(fingers, static_cast<std::uint8_t>(v)), c)) return v;
  return -1;
}

// Every shaded rectangle is an axis-aligned union of whole cells, no cell is covered twice,
// and a cell is covered, in its value's colour, exactly when the atlas draws it.
void expect_cells_cover_atlas(const Case& c) {
  AtlasFigureOptions opt;
  opt.curve_grid = 128;  // the curves are not looked at here
  const AtlasFigure fig = atlas_figure(*c.curve, c.mu, c.request, c.atlas, opt);
  const int n = c.request.res;
  const double h = kTwoPi / n;
  std::vector<int> covered(static_cast<std::size_t>(n) * n, -1);
  ASSERT_LE(fig.cells_begin, fig.cells_end);
  for (std::size_t k = fig.cells_begin; k < fig.cells_end; ++k) {
    const auto* p = std::get_if<FilledPolygon>(&fig.scene.items[k]);
    ASSERT_NE(p, nullptr) << "item " << k << " is not a filled polygon";
    ASSERT_EQ(p->points.size(), 4u);
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const Vec2& q : p->points) {
      x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x());
      y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
    }
    for (const Vec2& q : p->points) {
      EXPECT_TRUE((q.x() == x0 || q.x() == x1) && (q.y() == y0 || q.y() == y1))
          << "item " << k << " is not an axis-aligned rectangle";
    }
    // Its corners on cell boundaries.
    const double a0 = x0 / h, a1 = x1 / h, b0 = y0 / h, b1 = y1 / h;
    const long i0 = std::lround(a0), i1 = std::lround(a1), j0 = std::lround(b0),
               j1 = std::lround(b1);
    ASSERT_NEAR(a0, i0, 1e-9);
    ASSERT_NEAR(a1, i1, 1e-9);
    ASSERT_NEAR(b0, j0, 1e-9);
    ASSERT_NEAR(b1, j1, 1e-9);
    ASSERT_TRUE(0 <= i0 && i0 < i1 && i1 <= n && 0 <= j0 && j0 < j1 && j1 <= n);
    const int v = value_of_color(c.request.fingers, p->fill);
    ASSERT_GT(v, 0) << "item " << k << " has no cell colour";
    for (long i = i0; i < i1; ++i) {
      for (long j = j0; j < j1; ++j) {
        int& cell = covered[static_cast<std::size_t>(i * n + j)];
        EXPECT_EQ(cell, -1) << "cell (" << i << ", " << j << ") covered twice";
        cell = v;
      }
    }
  }
  std::size_t drawn = 0, mismatches = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const std::uint8_t a = c.atlas.cells[static_cast<std::size_t>(i * n + j)];
      const int got = covered[static_cast<std::size_t>(i * n + j)];
      const Color want = atlas_cell_color(c.request.fingers, a);
      if (want.a == 0) {
        mismatches += got != -1;
      } else {
        ++drawn;
        mismatches += !same_color(
            atlas_cell_color(c.request.fingers, static_cast<std::uint8_t>(got < 0 ? 0 : got)),
            want);
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(drawn, 0u);
  // Merging runs keeps the item count well below the cell count.
  EXPECT_LT(fig.cells_end - fig.cells_begin, drawn / 2 + 1);
}

TEST(AtlasFigure, TwoFingerRectanglesCoverExactlyTheFcCells) {
  for (const int n : {64, 301}) {
    SCOPED_TRACE("N = " + std::to_string(n));
    expect_cells_cover_atlas(make_case("ellipse:4,2.5", 0.3, 2, n));
  }
  expect_cells_cover_atlas(make_case("superellipse:3,2,4", 0.5, 2, 128));
}

TEST(AtlasFigure, SliceRectanglesCoverExactlyEachRegionType) {
  for (const double u3 : {1.0, 4.0}) {
    SCOPED_TRACE("u3 = " + std::to_string(u3));
    const Case c = make_case("ellipse:4,2.5", 0.3, 3, 160, u3);
    expect_cells_cover_atlas(c);
  }
  // The disk slice has every region type of Fig. 4, gait transition regions included.
  const Case disk = make_case("circle:1", 0.3, 3, 160, 1.0);
  std::array<std::size_t, 16> by_value{};
  for (const std::uint8_t v : disk.atlas.cells) ++by_value[v];
  EXPECT_GT(by_value[kPair12], 0u);
  EXPECT_GT(by_value[kPair13], 0u);
  EXPECT_GT(by_value[kPair23], 0u);
  EXPECT_GT(by_value[kTriple], 0u);
  EXPECT_GT(by_value[kPair12 | kPair13] + by_value[kPair12 | kPair23] + by_value[kPair13 | kPair23],
            0u);
  expect_cells_cover_atlas(disk);
}

TEST(AtlasFigure, CellCentresAndTheViewAgree) {
  const Case c = make_case("ellipse:4,2.5", 0.3, 2, 64);
  const AtlasFigure fig = atlas_figure(*c.curve, c.mu, c.request, c.atlas);
  const View& v = fig.scene.view;
  // The view has the image's aspect, so nothing is widened and the square is square.
  EXPECT_NEAR((v.x_max - v.x_min) / (v.y_max - v.y_min),
              static_cast<double>(fig.width) / fig.height, 1e-12);
  const PixelMap map = pixel_map(v, fig.width, fig.height);
  const Vec2 lo = map.to_pixel(Vec2(0, 0)), hi = map.to_pixel(Vec2(kTwoPi, kTwoPi));
  EXPECT_NEAR(hi.x() - lo.x(), lo.y() - hi.y(), 1e-9);
  EXPECT_GT(lo.x(), 0);
  EXPECT_LT(hi.x(), fig.width);
  EXPECT_GT(hi.y(), 0);
  EXPECT_LT(lo.y(), fig.height);
  EXPECT_EQ(cell_centre_world(0, 63, 64), Vec2(atlas_cell_u(0, 64), atlas_cell_u(63, 64)));
  const Vec2 centre = map.to_pixel(cell_centre_world(10, 20, 64));
  EXPECT_NEAR(centre.x(), lo.x() + (10.5 / 64) * (hi.x() - lo.x()), 1e-9);
  EXPECT_NEAR(centre.y(), lo.y() - (20.5 / 64) * (lo.y() - hi.y()), 1e-9);
}

// max |f| over a grid: the scale the residuals are measured against.
double function_scale(const FcSurface& s, const Curve& curve, double mu) {
  double scale = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const std::array<double, 2> q{atlas_cell_u(i, 64), atlas_cell_u(j, 64)};
      scale = std::max(scale, std::fabs(evaluate(s, curve, mu, q)));
    }
  return scale;
}

TEST(AtlasFigure, FcCurvesLieOnTheZerosOfTheirSurfaces) {
  for (const auto& [spec, mu] : std::vector<std::pair<std::string, double>>{
           {"ellipse:4,2.5", 0.3}, {"superellipse:3,2,4", 0.5}, {"ellipse:1,3", 0.1}}) {
    SCOPED_TRACE(spec);
    const std::shared_ptr<const Curve> curve = parse_object_spec(spec);
    const std::vector<FcCurve> curves = fc_curves_c2(*curve, mu, 512);
    const std::vector<FcSurface> surfaces = fc_surfaces(2);
    ASSERT_EQ(curves.size(), 4u);
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const FcCurve& c = curves[k];
      EXPECT_EQ(c.surface.columns, surfaces[k].columns);
      EXPECT_NE(c.legend.find("(" + std::string(equation_number(c.surface.base)) + ")"),
                std::string::npos);
      const double scale = function_scale(c.surface, *curve, mu);
      ASSERT_GT(scale, 0);
      std::size_t points = 0;
      double length = 0, near_diagonal = 0;
      for (const std::vector<Vec2>& line : c.polylines) {
        ASSERT_GE(line.size(), 2u);
        for (std::size_t p = 0; p < line.size(); ++p) {
          const Vec2& u = line[p];
          ASSERT_TRUE(u.x() >= 0 && u.x() <= kTwoPi && u.y() >= 0 && u.y() <= kTwoPi);
          const std::array<double, 2> q{u.x(), u.y()};
          ASSERT_LE(std::fabs(evaluate(c.surface, *curve, mu, q)), 1e-9 * scale)
              << c.legend << " at (" << u.x() << ", " << u.y() << ")";
          ++points;
          if (p > 0) {
            const double d = (u - line[p - 1]).norm();
            // Consecutive points are neighbours on the grid (no jumps across the square).
            EXPECT_LT(d, 2 * kTwoPi / 512);
            length += d;
            if (std::fabs(std::sin(0.5 * (u.y() - u.x()))) < 0.02) near_diagonal += d;
          }
        }
      }
      EXPECT_GT(points, 100u) << c.legend;
      // The diagonal u1 = u2, where every 2-contact TSP vanishes, is not traced.
      EXPECT_LT(near_diagonal, 0.05 * length) << c.legend;
    }
  }
}

TEST(AtlasFigure, DiskFcCurvesAreTheLinesOfEq61) {
  const double mu = 0.3;
  const std::shared_ptr<const Curve> disk = parse_object_spec("circle:1");
  const double c = 2 * std::atan(1 / mu);
  // Both values of u1 − u2 (mod 2π), c and 2π − c, appear, each over its full length √2·2π
  // in the square (a line u1 − u2 = d crosses it over √2 (2π − |d|), and d and d − 2π
  // together make √2·2π).
  std::array<double, 2> length{};
  for (const FcCurve& fc : fc_curves_c2(*disk, mu, 1024)) {
    for (const std::vector<Vec2>& line : fc.polylines) {
      for (std::size_t p = 0; p < line.size(); ++p) {
        const double d = std::fmod(line[p].x() - line[p].y() + 2 * kTwoPi, kTwoPi);
        const double e0 = std::fabs(d - c), e1 = std::fabs(d - (kTwoPi - c));
        ASSERT_LE(std::min(e0, e1), 1e-9)
            << fc.legend << " at (" << line[p].x() << ", " << line[p].y() << ")";
        if (p > 0) length[e0 < e1 ? 0 : 1] += (line[p] - line[p - 1]).norm();
      }
    }
  }
  // Four curves, two lines: each line is traced by two of the four surfaces.
  EXPECT_NEAR(length[0], 2 * std::sqrt(2.0) * kTwoPi, 1e-3);
  EXPECT_NEAR(length[1], 2 * std::sqrt(2.0) * kTwoPi, 1e-3);
}

TEST(AtlasFigure, VolumeViewKeepsItsFaceBudget) {
  const Case c = make_case("ellipse:4,2.5", 0.3, 3, 96);
  AtlasFigureOptions opt;
  opt.max_faces = 40000;
  const AtlasFigure fig = atlas_figure(*c.curve, c.mu, c.request, c.atlas, opt);
  EXPECT_GE(fig.subsample, 1);
  EXPECT_LE(fig.cells_end - fig.cells_begin, opt.max_faces);
  EXPECT_GT(fig.cells_end - fig.cells_begin, 1000u);
  for (std::size_t k = fig.cells_begin; k < fig.cells_end; ++k) {
    const auto* p = std::get_if<FilledPolygon>(&fig.scene.items[k]);
    ASSERT_NE(p, nullptr);
    ASSERT_EQ(p->points.size(), 4u);
    for (const Vec2& q : p->points) {
      EXPECT_TRUE(q.x() > fig.scene.view.x_min && q.x() < fig.scene.view.x_max &&
                  q.y() > fig.scene.view.y_min && q.y() < fig.scene.view.y_max);
    }
  }
  // The default budget keeps the whole scene far below 200k items.
  const AtlasFigure f2 = atlas_figure(*c.curve, c.mu, c.request, c.atlas);
  EXPECT_LE(f2.cells_end - f2.cells_begin, AtlasFigureOptions{}.max_faces);
  EXPECT_LT(f2.scene.items.size(), 200000u);
  EXPECT_GE(f2.subsample, fig.subsample);  // a smaller budget, a coarser sampling
}

// Whether fill is base shaded by some factor in (0, 1] (a voxel face of that colour).
bool shade_of(const Color& fill, const Color& base) {
  const float f = fill.g / base.g;
  return f > 0 && f <= 1 && std::fabs(fill.r - f * base.r) < 1e-5f &&
         std::fabs(fill.b - f * base.b) < 1e-5f;
}

TEST(AtlasFigure, VolumeViewDrawsTheNearerVoxelLater) {
  // Two voxels of an 8³ atlas: B = A + (1, −1, 1) lies towards the viewer (the camera looks
  // from the +u1, −u2, +u3 side), and their images overlap, so all of B's faces come after
  // all of A's. Each shows its three visible faces.
  AtlasRequest req;
  req.fingers = 3;
  req.res = 8;
  Atlas atlas;
  atlas.shape = {8, 8, 8};
  atlas.cells.assign(512, 0);
  atlas.cells[(2 * 8 + 5) * 8 + 2] = kPair12;  // A
  atlas.cells[(3 * 8 + 4) * 8 + 3] = kPair13;  // B
  const std::shared_ptr<const Curve> curve = parse_object_spec("circle:1");
  const AtlasFigure fig = atlas_figure(*curve, 0.3, req, atlas);
  EXPECT_EQ(fig.subsample, 1);
  ASSERT_EQ(fig.cells_end - fig.cells_begin, 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& face = std::get<FilledPolygon>(fig.scene.items[fig.cells_begin + k]);
    EXPECT_TRUE(shade_of(face.fill, k < 3 ? kRegionF12 : kRegionF13)) << "face " << k;
  }
}

TEST(AtlasFigure, RejectsAnAtlasThatDoesNotFitTheRequest) {
  Case c = make_case("ellipse:4,2.5", 0.3, 2, 16);
  AtlasRequest other = c.request;
  other.res = 17;
  EXPECT_THROW(atlas_figure(*c.curve, c.mu, other, c.atlas), std::invalid_argument);
  other = c.request;
  other.fingers = 3;
  EXPECT_THROW(atlas_figure(*c.curve, c.mu, other, c.atlas), std::invalid_argument);
  AtlasFigureOptions tiny;
  tiny.width = 100;
  EXPECT_THROW(atlas_figure(*c.curve, c.mu, c.request, c.atlas, tiny), std::invalid_argument);
  EXPECT_THROW(fc_curves_c2(*c.curve, c.mu, 4), std::invalid_argument);
  EXPECT_THROW(fc_curves_c2(*c.curve, -1.0, 64), std::invalid_argument);
}

// --- Drawn: atlas.png agrees with atlas.npy cell for cell where the cells are drawn. ---

std::array<int, 3> rgb(const Color& c) {
  auto q = [](float x) { return static_cast<int>(std::lround(x * 255.0f)); };
  return {q(c.r), q(c.g), q(c.b)};
}

bool near_rgb(const std::array<std::uint8_t, 4>& px, const std::array<int, 3>& want, int tol) {
  return std::abs(px[0] - want[0]) <= tol && std::abs(px[1] - want[1]) <= tol &&
         std::abs(px[2] - want[2]) <= tol;
}

// Draws the figure and, separately, only what lies over the cells (curves, frame, ticks,
// legend, labels). Every cell whose centre pixel the overlay leaves white must show its
// atlas value's colour there, or white where the atlas draws nothing.
void expect_pixels_match_atlas(const Case& c, std::size_t min_checked) {
  const AtlasFigure fig = atlas_figure(*c.curve, c.mu, c.request, c.atlas);
  Renderer renderer(RendererOptions{fig.width, fig.height, 4});
  const ImageRgba8 image = renderer.draw(fig.scene);
  Scene overlay = fig.scene;
  overlay.items.erase(overlay.items.begin() + static_cast<std::ptrdiff_t>(fig.cells_begin),
                      overlay.items.begin() + static_cast<std::ptrdiff_t>(fig.cells_end));
  const ImageRgba8 over = renderer.draw(overlay);
  if (const char* dir = std::getenv("FINGERGAIT_TEST_IMAGES")) {
    write_png(std::string(dir) + "/atlas_figure_" + std::to_string(c.request.fingers) + ".png",
              image);
  }
  const std::array<int, 3> white = rgb(kAtlasBackground);
  const PixelMap map = pixel_map(fig.scene.view, fig.width, fig.height);
  const int n = c.request.res;
  std::size_t checked = 0, wrong = 0, drawn = 0;
  for (int i1 = 0; i1 < n; ++i1) {
    for (int i2 = 0; i2 < n; ++i2) {
      const Vec2 p = map.to_pixel(cell_centre_world(i1, i2, n));
      const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
      ASSERT_TRUE(x >= 0 && x < fig.width && y >= 0 && y < fig.height);
      if (!near_rgb(over.at(x, y), white, 0)) continue;
      ++checked;
      const std::uint8_t v = c.atlas.cells[static_cast<std::size_t>(i1 * n + i2)];
      const Color want = atlas_cell_color(c.request.fingers, v);
      drawn += want.a > 0;
      const bool ok = near_rgb(image.at(x, y), want.a > 0 ? rgb(want) : white, 2);
      // Only the FC shade, no other cell colour, and only where the atlas says so.
      wrong += !ok;
      EXPECT_TRUE(ok) << "cell (" << i1 << ", " << i2 << ") value " << int(v) << " at pixel (" << x
                      << ", " << y << "): " << int(image.at(x, y)[0]) << " "
                      << int(image.at(x, y)[1]) << " " << int(image.at(x, y)[2]);
      if (wrong > 10) return;
    }
  }
  EXPECT_GE(checked, min_checked);
  EXPECT_GT(drawn, 0u);
}

TEST(AtlasFigureDrawn, TwoFingerPngAgreesWithTheAtlasCellForCell) {
  expect_pixels_match_atlas(make_case("ellipse:4,2.5", 0.3, 2, 64), 64 * 64 * 3 / 4);
}

TEST(AtlasFigureDrawn, SlicePngAgreesWithTheAtlasInEachRegionColour) {
  expect_pixels_match_atlas(make_case("ellipse:4,2.5", 0.3, 3, 64, 1.0), 64 * 64 * 3 / 4);
  expect_pixels_match_atlas(make_case("circle:1", 0.3, 3, 64, 1.0), 64 * 64 * 3 / 4);
}

}  // namespace
}  // namespace fingergait::render

// Fig. 7: the contact trajectory in C3 (cspace_figure).
namespace fingergait::render {
namespace {

sim::TrajectoryRow path_row(double t, unsigned touching, const Vec3& u) {
  sim::TrajectoryRow r;
  r.t = t;
  r.contacts.resize(3);
  for (int i = 0; i < 3; ++i) {
    r.contacts[static_cast<std::size_t>(i)].touching = (touching >> i) & 1u;
    r.contacts[static_cast<std::size_t>(i)].u = u[i];
  }
  return r;
}

CspaceOptions small_cspace() {
  CspaceOptions opt;
  opt.res = 16;  // the voxels are not looked at here
  return opt;
}

const std::shared_ptr<const Curve>& ellipse() {
  static const std::shared_ptr<const Curve> c = parse_object_spec("ellipse:4,2.5");
  return c;
}

void expect_piece_drawn(const CspaceFigure& f, const CspacePiece& p) {
  const auto* line = std::get_if<Polyline>(&f.figure.scene.items[p.item]);
  ASSERT_NE(line, nullptr);
  ASSERT_EQ(line->points.size(), p.points.size());
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    const Vec2 want = c3_project(p.points[k]);
    EXPECT_NEAR(line->points[k].x(), want.x(), 1e-12);
    EXPECT_NEAR(line->points[k].y(), want.y(), 1e-12);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(p.points[k][c], 0.0);
      EXPECT_LE(p.points[k][c], kTwoPi);
    }
  }
}

TEST(CspaceFigure, PathPointsAreTheRowsUs) {
  std::vector<sim::TrajectoryRow> rows;
  for (int k = 0; k <= 20; ++k)
    rows.push_back(path_row(0.1 * k, 7u, Vec3(1 + 0.01 * k, 2 + 0.02 * k, 3 - 0.01 * k)));
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, rows, small_cspace());
  EXPECT_TRUE(f.jumps.empty());
  ASSERT_EQ(f.pieces.size(), 1u);
  const CspacePiece& p = f.pieces[0];
  EXPECT_EQ(p.touching, 7u);
  ASSERT_EQ(p.points.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (int c = 0; c < 3; ++c)
      EXPECT_DOUBLE_EQ(p.points[k][c], rows[k].contacts[static_cast<std::size_t>(c)].u);
  expect_piece_drawn(f, p);
  // The path lies over the voxels: after them in painter's order.
  EXPECT_GE(p.item, f.figure.cells_end);
  // Its image in the plotting area, inside the view.
  const View& v = f.figure.scene.view;
  for (const sim::TrajectoryRow& r : rows) {
    const Vec2 q = c3_project(Vec3(r.contacts[0].u, r.contacts[1].u, r.contacts[2].u));
    EXPECT_TRUE(q.x() > v.x_min && q.x() < v.x_max && q.y() > v.y_min && q.y() < v.y_max);
  }
}

TEST(CspaceFigure, AGaitJumpIsDashedWithMarkersAtBothEnds) {
  std::vector<sim::TrajectoryRow> rows;
  double t = 0;
  for (int k = 0; k < 10; ++k) rows.push_back(path_row(t++, 7u, Vec3(1 + 0.01 * k, 2, 3)));
  const Vec3 lift(1.09, 2, 3);
  // Finger 2 is lifted (its u in the rows is meaningless) while 1 and 3 go on rolling.
  for (int k = 1; k <= 5; ++k) rows.push_back(path_row(t++, 5u, Vec3(1.09 + 0.01 * k, 0, 3)));
  const Vec3 place(1.14, 3.2, 3);
  rows.push_back(path_row(t++, 7u, place));
  for (int k = 1; k <= 5; ++k) rows.push_back(path_row(t++, 7u, Vec3(1.14 + 0.01 * k, 3.2, 3)));
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, rows, small_cspace());

  ASSERT_EQ(f.jumps.size(), 1u);
  const CspaceJump& j = f.jumps[0];
  EXPECT_EQ(j.finger, 1);
  EXPECT_EQ(j.row, 15u);
  // From the lift point held by finger 2 (where the others had rolled) to the new contact.
  EXPECT_NEAR(j.from.x(), 1.14, 1e-12);
  EXPECT_DOUBLE_EQ(j.from.y(), lift.y());
  EXPECT_DOUBLE_EQ(j.to.y(), place.y());
  EXPECT_NEAR(j.to.x(), place.x(), 1e-12);
  // Separate dashes along the projected jump, none of them a solid piece.
  ASSERT_GE(j.dashes.size(), 3u);
  const Vec2 a = c3_project(j.from), b = c3_project(j.to);
  const Vec2 dir = (b - a).normalized();
  for (const std::size_t item : j.dashes) {
    const auto* d = std::get_if<Polyline>(&f.figure.scene.items[item]);
    ASSERT_NE(d, nullptr);
    ASSERT_EQ(d->points.size(), 2u);
    for (const Vec2& q : d->points) EXPECT_NEAR(std::fabs(cross2(dir, q - a)), 0.0, 1e-9);
    EXPECT_LT((d->points[1] - d->points[0]).norm(), 0.5 * (b - a).norm());
    for (const CspacePiece& p : f.pieces) EXPECT_NE(p.item, item);
  }
  for (std::size_t k = 0; k < 2; ++k) {
    const auto* m = std::get_if<Disk>(&f.figure.scene.items[j.markers[k]]);
    ASSERT_NE(m, nullptr);
    const Vec2 at = k == 0 ? a : b;
    EXPECT_NEAR((m->centre - at).norm(), 0.0, 1e-12);
  }
  // Solid pieces: all three touching, then 1 and 3 while 2 is lifted, then all three again
  // after the jump; no solid piece contains the jump.
  ASSERT_EQ(f.pieces.size(), 3u);
  EXPECT_EQ(f.pieces[0].touching, 7u);
  EXPECT_EQ(f.pieces[1].touching, 5u);
  EXPECT_EQ(f.pieces[2].touching, 7u);
  EXPECT_LT((f.pieces[1].points.back() - j.from).norm(), 1e-12);
  EXPECT_LT((f.pieces[2].points.front() - j.to).norm(), 1e-12);
  for (const CspacePiece& p : f.pieces) {
    expect_piece_drawn(f, p);
    for (const Vec3& q : p.points) EXPECT_TRUE(q.y() == 2 || q.y() == 3.2);
  }
}

TEST(CspaceFigure, WrapAroundBreaksTheLine) {
  std::vector<sim::TrajectoryRow> rows;
  // u1 from 6.1 up through 2π to 0.3 (in [0, 2π) as a row holds it), u3 down through 0.
  for (int k = 0; k <= 25; ++k) {
    const double u1 = std::fmod(6.1 + 0.02 * k, kTwoPi);
    const double u3 = std::fmod(0.205 - 0.01 * k + kTwoPi, kTwoPi);
    rows.push_back(path_row(k, 7u, Vec3(u1, 2.0, u3)));
  }
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, rows, small_cspace());
  EXPECT_TRUE(f.jumps.empty());
  // Broken where u1 wraps (k between 9 and 10) and where u3 wraps (k between 20 and 21).
  ASSERT_EQ(f.pieces.size(), 3u);
  EXPECT_DOUBLE_EQ(f.pieces[0].points.back().x(), kTwoPi);
  EXPECT_DOUBLE_EQ(f.pieces[1].points.front().x(), 0.0);
  EXPECT_NEAR(f.pieces[0].points.back().z(), f.pieces[1].points.front().z(), 1e-12);
  EXPECT_NEAR(f.pieces[1].points.back().z(), 0.0, 1e-12);
  EXPECT_NEAR(f.pieces[2].points.front().z(), kTwoPi, 1e-12);
  std::size_t total = 0;
  for (const CspacePiece& p : f.pieces) {
    expect_piece_drawn(f, p);
    for (std::size_t k = 1; k < p.points.size(); ++k)
      EXPECT_LT((p.points[k] - p.points[k - 1]).norm(), 0.05);  // no segment across the cube
    total += p.points.size();
  }
  // Every row's point, plus the two ends added at each break.
  EXPECT_EQ(total, rows.size() + 4);
}

// A points file deep in a long path: the title names the file alone and stays inside the
// image (it was cut off at the right).
TEST(CspaceFigure, TheTitleStaysWithinTheImage) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("fingergait_title_" + std::string(90, 'x')) /
                                    "shapes_from_a_colleague";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "egg_48_points.txt";
  {
    std::ofstream out(file);
    for (int k = 0; k < 48; ++k) {
      const double t = kTwoPi * k / 48;
      out << 4 * std::cos(t) << " " << 2.6 * std::sin(t) * (1 - 0.12 * std::cos(t)) << "\n";
    }
  }
  const std::shared_ptr<const Curve> egg = parse_object_spec("points:" + file.string());
  std::vector<sim::TrajectoryRow> rows;
  for (int k = 0; k <= 4; ++k) rows.push_back(path_row(0.1 * k, 7u, Vec3(1, 2 + 0.01 * k, 3)));
  CspaceOptions opt = small_cspace();
  opt.width = 640;
  opt.height = 480;
  const CspaceFigure f = cspace_figure(*egg, 0.3, rows, opt);
  int titles = 0;
  for (const Item& item : f.figure.scene.items) {
    const auto* label = std::get_if<Label>(&item);
    if (label == nullptr || label->text.rfind("Contact trajectory", 0) != 0) continue;
    ++titles;
    EXPECT_NE(label->text.find("points:egg_48_points.txt, μ = 0.3"), std::string::npos)
        << label->text;
    EXPECT_EQ(label->text.find(dir.string()), std::string::npos) << label->text;
    // Its extent in pixels (a label's position and size are pixels), at the 0.6 em per
    // glyph the figures lay text out with.
    std::size_t glyphs = 0;
    for (const unsigned char c : label->text) glyphs += (c & 0xC0) != 0x80;
    EXPECT_GE(label->x, 0.0);
    EXPECT_LE(label->x + 0.6 * label->size * static_cast<double>(glyphs), opt.width);
    EXPECT_GE(label->size, 8.0);  // still legible
  }
  EXPECT_EQ(titles, 1);
  std::filesystem::remove_all(dir.parent_path());
}

// Each roll (two fingers or more in touch) is drawn again, magnified, in a box under the
// legend, numbered, with its magnification against the cube.
TEST(CspaceFigure, TheRollsAreMagnifiedUnderTheLegend) {
  std::vector<sim::TrajectoryRow> rows;
  for (int k = 0; k <= 10; ++k) rows.push_back(path_row(0.1 * k, 7u, Vec3(1 + 0.002 * k, 2, 3)));
  for (int k = 0; k <= 10; ++k)
    rows.push_back(path_row(1.1 + 0.1 * k, 3u, Vec3(1.02, 2 - 0.003 * k, 3)));
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, rows, small_cspace());
  ASSERT_EQ(f.pieces.size(), 2u);
  int heading = 0;
  std::vector<double> magnification;
  for (const Item& item : f.figure.scene.items) {
    const auto* label = std::get_if<Label>(&item);
    if (label == nullptr) continue;
    if (label->text == "the rolls, magnified") ++heading;
    const std::size_t x = label->text.find("  ×");
    if (x != std::string::npos) {
      EXPECT_EQ(label->text.substr(0, x), std::to_string(magnification.size() + 1));
      magnification.push_back(std::stod(label->text.substr(x + 4)));
      EXPECT_GT(label->x, 0.6 * 960);  // beside the cube, under the legend
    }
  }
  EXPECT_EQ(heading, 1);
  ASSERT_EQ(magnification.size(), 2u);
  // A roll of 0.02 and one of 0.03 rad: tens of times their size in the cube.
  EXPECT_GT(magnification[0], 20.0);
  EXPECT_GT(magnification[1], 10.0);
}

TEST(CspaceFigure, RejectsRowsOfAnotherHand) {
  std::vector<sim::TrajectoryRow> rows{path_row(0, 3u, Vec3(1, 2, 3))};
  rows[0].contacts.resize(2);
  EXPECT_THROW(cspace_figure(*ellipse(), 0.3, rows, small_cspace()), std::invalid_argument);
  EXPECT_THROW(cspace_figure(*ellipse(), 0.3, {}, small_cspace()), std::invalid_argument);
}

TEST(CspaceFigureDrawn, ThePathIsDarkWhereItIsProjected) {
  std::vector<sim::TrajectoryRow> rows;
  for (int k = 0; k <= 40; ++k)
    rows.push_back(path_row(k, 7u, Vec3(0.5 + 0.1 * k, 1.5 + 0.05 * k, 2.0 + 0.08 * k)));
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, rows);
  Renderer renderer(RendererOptions{f.figure.width, f.figure.height, 4});
  const ImageRgba8 image = renderer.draw(f.figure.scene);
  const PixelMap map = pixel_map(f.figure.scene.view, f.figure.width, f.figure.height);
  for (int k = 5; k <= 35; k += 10) {
    const Vec2 p = map.to_pixel(c3_project(Vec3(0.5 + 0.1 * k, 1.5 + 0.05 * k, 2.0 + 0.08 * k)));
    const int x = static_cast<int>(p.x()), y = static_cast<int>(p.y());
    const std::uint8_t* px = image.pixels.data() + 4 * (static_cast<std::size_t>(y) *
                                                            static_cast<std::size_t>(image.width) +
                                                        static_cast<std::size_t>(x));
    EXPECT_LT(px[0] + px[1] + px[2], 3 * 60) << "row " << k << " at pixel " << x << ", " << y;
  }
}

}  // namespace
}  // namespace fingergait::render
