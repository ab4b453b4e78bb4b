// Tests the C-space figures (Figs. 2, 4, 6): cells, FC-curves (eq. 6.1), pixels against the atlas.
#include "fingergait/figures/atlas_figure.h"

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
#include "fingergait/core/types.h"
#include "fingergait/render/png_writer.h"
#include "fingergait/render/renderer.h"

namespace fingergait::figures {
namespace {

using render::Color;
using render::FilledPolygon;
using render::ImageRgba8;
using render::pixel_map;
using render::PixelMap;
using render::Renderer;
using render::RendererOptions;
using render::Scene;
using render::View;
using render::write_png;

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
}  // namespace fingergait::figures
