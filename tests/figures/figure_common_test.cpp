// Tests what the C-space figures share (figures/src/figure_common.h) against values worked
// out by hand: the text and colour helpers, the page's fit of a world box into a pixel box,
// the square's layout and its axis ticks, the cells' rectangles for a hand-made atlas, the
// title's size, the legend's rows, the camera and the cube's voxel faces by counting.
#include "figure_common.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/curve.h"

namespace fingergait::figures::internal {
namespace {

using render::Color;
using render::FilledPolygon;
using render::Label;
using render::Polyline;
using render::Scene;

bool same(const Color& a, const Color& b, float tol = 0.0f) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol &&
         std::abs(a.a - b.a) <= tol;
}

TEST(FigureText, SubscriptsNumbersAndWidths) {
  EXPECT_EQ(sub(0), "\xe2\x82\x80");  // U+2080
  EXPECT_EQ(sub(3), "\xe2\x82\x83");
  EXPECT_EQ(sub(9), "\xe2\x82\x89");
  EXPECT_EQ(sub(12), sub(2));
  EXPECT_EQ(fmt(1.0), "1");
  EXPECT_EQ(fmt(kPi), "3.14159");
  EXPECT_EQ(fmt(1e-7), "1e-07");
  EXPECT_EQ(fmt(-2.5e6), "-2.5e+06");
  // 0.6 em a code point: "abc" 3, "θ = π" 5, "F₁₂" 3.
  EXPECT_DOUBLE_EQ(text_width("abc", 10), 18.0);
  EXPECT_DOUBLE_EQ(text_width("\xce\xb8 = \xcf\x80", 20), 60.0);
  EXPECT_DOUBLE_EQ(text_width("F" + sub(1) + sub(2), 10), 18.0);
  EXPECT_DOUBLE_EQ(text_width("", 10), 0.0);
}

TEST(FigureColour, ShadedLightenedAndRectangles) {
  EXPECT_TRUE(same(shaded(Color{0.5f, 1.0f, 0.2f, 0.7f}, 0.5f), Color{0.25f, 0.5f, 0.1f, 0.7f}));
  // x + f (1 - x): 0.2 → 0.6, 0.6 → 0.8, 1 stays 1; alpha kept.
  EXPECT_TRUE(
      same(lightened(Color{0.2f, 0.6f, 1.0f, 0.4f}, 0.5f), Color{0.6f, 0.8f, 1.0f, 0.4f}, 1e-7f));
  EXPECT_TRUE(same(lightened(Color{0.2f, 0.6f, 1.0f, 1.0f}, 0.0f), Color{0.2f, 0.6f, 1.0f, 1.0f}));
  const FilledPolygon r = rect(1, 2, 3, 5, kRegionF13);
  ASSERT_EQ(r.points.size(), 4u);
  EXPECT_EQ(r.points[0], Vec2(1, 2));
  EXPECT_EQ(r.points[1], Vec2(3, 2));
  EXPECT_EQ(r.points[2], Vec2(3, 5));
  EXPECT_EQ(r.points[3], Vec2(1, 5));
  EXPECT_TRUE(same(r.fill, kRegionF13));
  EXPECT_EQ(r.outline_width, 0.0);
}

// The world box [0, 2] × [0, 1] into the pixel box [100, 300] × [50, 250] of a 400 x 300
// image: 100 px a unit (the width limits), the world centre (1, 0.5) at the box's centre
// (200, 150), so the view is [-1, 3] × [-1, 2], the image's aspect.
TEST(Page, FitsTheWorldBoxIntoThePixelBox) {
  Scene scene;
  Page page(scene, 400, 300);
  page.fit(0, 2, 0, 1, 100, 300, 50, 250);
  EXPECT_DOUBLE_EQ(page.scale(), 100.0);
  EXPECT_DOUBLE_EQ(scene.view.x_min, -1.0);
  EXPECT_DOUBLE_EQ(scene.view.x_max, 3.0);
  EXPECT_DOUBLE_EQ(scene.view.y_min, -1.0);
  EXPECT_DOUBLE_EQ(scene.view.y_max, 2.0);
  EXPECT_TRUE(page.px(Vec2(0, 0)).isApprox(Vec2(100, 200)));
  EXPECT_TRUE(page.px(Vec2(2, 1)).isApprox(Vec2(300, 100)));
  EXPECT_TRUE(page.world(300, 100).isApprox(Vec2(2, 1)));
  EXPECT_TRUE(page.world(0, 300).isApprox(Vec2(-1, -1)));
  // The same through the renderer's map of the view: no widening.
  const render::PixelMap map = render::pixel_map(scene.view, 400, 300);
  EXPECT_DOUBLE_EQ(map.scale, 100.0);
  EXPECT_TRUE(map.to_pixel(Vec2(1, 0.5)).isApprox(Vec2(200, 150)));
}

// Labels at, centred on or ending at x (0.6 em a glyph); a line and a rectangle given in
// pixels land on those pixels.
TEST(Page, ItemsPlacedInPixels) {
  Scene scene;
  Page page(scene, 400, 300);
  page.fit(0, 4, 0, 3, 0, 400, 0, 300);  // 100 px a unit, world (x, y) at (100 x, 300 - 100 y)
  page.label(10, 20, "abcd", 10);
  page.label_centred(100, 50, "abcd", 10);
  page.label_right(100, 60, "abcd", 10);
  page.line_px(Vec2(50, 250), Vec2(150, 200), kRegionF12, 2.5);
  page.rect_px(10, 20, 50, 60, kFcShade, kFigureInk);
  page.rect_px(10, 20, 50, 60, kFcShade);
  ASSERT_EQ(scene.items.size(), 6u);
  const auto& l0 = std::get<Label>(scene.items[0]);
  EXPECT_EQ(l0.x, 10.0);
  EXPECT_EQ(l0.y, 20.0);
  EXPECT_EQ(l0.size, 10.0);
  EXPECT_TRUE(same(l0.color, kFigureInk));
  EXPECT_DOUBLE_EQ(std::get<Label>(scene.items[1]).x, 100.0 - 12.0);
  EXPECT_DOUBLE_EQ(std::get<Label>(scene.items[2]).x, 100.0 - 24.0);
  const auto& line = std::get<Polyline>(scene.items[3]);
  ASSERT_EQ(line.points.size(), 2u);
  EXPECT_TRUE(line.points[0].isApprox(Vec2(0.5, 0.5)));
  EXPECT_TRUE(line.points[1].isApprox(Vec2(1.5, 1.0)));
  EXPECT_EQ(line.width, 2.5);
  const auto& box = std::get<FilledPolygon>(scene.items[4]);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Vec2& p : box.points) {
    const Vec2 q = page.px(p);
    x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()),
    y1 = std::max(y1, q.y());
  }
  EXPECT_NEAR(x0, 10, 1e-9);
  EXPECT_NEAR(x1, 50, 1e-9);
  EXPECT_NEAR(y0, 20, 1e-9);
  EXPECT_NEAR(y1, 60, 1e-9);
  EXPECT_EQ(box.outline_width, 1.0);
  EXPECT_EQ(std::get<FilledPolygon>(scene.items[5]).outline_width, 0.0);
}

// s = height / 720; the square at (90 s, 70 s), its side the smaller of height - 160 s and
// width - 400 s; the legend 30 s right of it.
TEST(SquareLayout, ScaledWithTheHeight) {
  const SquareLayout a = square_layout(960, 720);
  EXPECT_DOUBLE_EQ(a.s, 1.0);
  EXPECT_DOUBLE_EQ(a.left, 90.0);
  EXPECT_DOUBLE_EQ(a.top, 70.0);
  EXPECT_DOUBLE_EQ(a.side, 560.0);
  EXPECT_DOUBLE_EQ(a.legend_x, 680.0);
  const SquareLayout narrow = square_layout(800, 720);
  EXPECT_DOUBLE_EQ(narrow.side, 400.0);
  EXPECT_DOUBLE_EQ(narrow.legend_x, 520.0);
  const SquareLayout small = square_layout(640, 480);
  EXPECT_DOUBLE_EQ(small.s, 2.0 / 3.0);
  EXPECT_NEAR(small.left, 60.0, 1e-12);
  EXPECT_NEAR(small.side, 480.0 - 320.0 / 3.0, 1e-12);
  EXPECT_NEAR(small.legend_x, 60.0 + 1120.0 / 3.0 + 20.0, 1e-12);
}

// An (N, N) atlas of 4 x 4, rows i1 (u1, x) of cells i2 (u2, y):
//   i1 = 0: 1 1 0 2        A: u1 [0, 2h), u2 [0, 2h), value 1 (rows 0, 1 repeat the run)
//   i1 = 1: 1 1 0 2        B: u1 [2h, 3h), u2 [h, 3h), value 1
//   i1 = 2: 0 1 1 2        C: u1 [0, 3h), u2 [3h, 4h), value 2
//   i1 = 3: 4 4 4 4        D: u1 [3h, 4h), u2 [0, 4h), value 4
// shaded as exactly these four rectangles, h = π/2, in the region colours.
TEST(SquareCells, HandMadeAtlasGivesItsFourRectangles) {
  Atlas atlas;
  atlas.shape = {4, 4};
  atlas.cells = {1, 1, 0, 2, 1, 1, 0, 2, 0, 1, 1, 2, 4, 4, 4, 4};
  AtlasFigure fig;
  Page page(fig.scene, 960, 720);
  const SquareLayout l = square_layout(960, 720);
  add(fig.scene, Label{});  // something before the cells
  square_cells(fig, page, l, 3, atlas);
  // The square [0, 2π]² on pixels [90, 650] × [70, 630].
  EXPECT_TRUE(page.px(Vec2(0, 0)).isApprox(Vec2(90, 630)));
  EXPECT_TRUE(page.px(Vec2(kTwoPi, kTwoPi)).isApprox(Vec2(650, 70)));
  EXPECT_EQ(fig.cells_begin, 1u);
  ASSERT_EQ(fig.cells_end, 5u);
  const double h = 0.5 * kPi;
  struct Want {
    double x0, y0, x1, y1;
    Color fill;
  };
  const std::vector<Want> want{{0, 0, 2 * h, 2 * h, kRegionF12},
                               {2 * h, h, 3 * h, 3 * h, kRegionF12},
                               {0, 3 * h, 3 * h, 4 * h, kRegionF13},
                               {3 * h, 0, 4 * h, 4 * h, kRegionF23}};
  std::vector<bool> found(want.size(), false);
  for (std::size_t k = fig.cells_begin; k < fig.cells_end; ++k) {
    const auto& p = std::get<FilledPolygon>(fig.scene.items[k]);
    for (std::size_t w = 0; w < want.size(); ++w) {
      const Want& e = want[w];
      if (std::abs(p.points[0].x() - e.x0) < 1e-12 && std::abs(p.points[0].y() - e.y0) < 1e-12 &&
          std::abs(p.points[2].x() - e.x1) < 1e-12 && std::abs(p.points[2].y() - e.y1) < 1e-12 &&
          same(p.fill, e.fill))
        found[w] = true;
    }
  }
  for (std::size_t w = 0; w < want.size(); ++w) EXPECT_TRUE(found[w]) << "rectangle " << w;
  // Two fingers: the same runs, all in the FC shade (value 1 only in such an atlas).
  Atlas two;
  two.shape = {2, 2};
  two.cells = {1, 0, 1, 1};  // u1 [0, h') × u2 [0, h'), and u1 [h', 2h') × u2 [0, 2h')
  AtlasFigure f2;
  Page p2(f2.scene, 960, 720);
  square_cells(f2, p2, l, 2, two);
  ASSERT_EQ(f2.cells_end - f2.cells_begin, 2u);
  for (const auto& item : f2.scene.items)
    EXPECT_TRUE(same(std::get<FilledPolygon>(item).fill, kFcShade));
}

// The frame, then per tick a line and a label on each axis, then the two axis names: 23
// items; the ticks at u = k π/2, a quarter of the square's side apart.
TEST(SquareAxes, TicksAQuarterOfTheSideApart) {
  Scene scene;
  Page page(scene, 960, 720);
  const SquareLayout l = square_layout(960, 720);
  page.fit(0, kTwoPi, 0, kTwoPi, l.left, l.left + l.side, l.top, l.top + l.side);
  square_axes(page, scene, l, "u1", "u2");
  ASSERT_EQ(scene.items.size(), 23u);
  const auto& frame = std::get<Polyline>(scene.items[0]);
  EXPECT_TRUE(frame.closed);
  EXPECT_EQ(frame.points.size(), 4u);
  const char* const names[] = {"0", "\xcf\x80/2", "\xcf\x80", "3\xcf\x80/2", "2\xcf\x80"};
  for (int k = 0; k < 5; ++k) {
    const std::size_t i = 1 + 4 * static_cast<std::size_t>(k);
    // Below the square: a 6 px tick down from its bottom edge at x = 90 + 140 k.
    const auto& tick = std::get<Polyline>(scene.items[i]);
    const Vec2 a = page.px(tick.points[0]), b = page.px(tick.points[1]);
    EXPECT_NEAR(a.x(), 90.0 + 140.0 * k, 1e-9);
    EXPECT_NEAR(b.x(), 90.0 + 140.0 * k, 1e-9);
    EXPECT_NEAR(a.y(), 630.0, 1e-9);
    EXPECT_NEAR(b.y(), 636.0, 1e-9);
    const auto& below = std::get<Label>(scene.items[i + 1]);
    EXPECT_EQ(below.text, names[k]);
    EXPECT_NEAR(below.x + 0.5 * text_width(below.text, below.size), 90.0 + 140.0 * k, 1e-9);
    // Left of it: a tick at y = 630 - 140 k, its label ending 11 px left of the edge.
    const auto& left_tick = std::get<Polyline>(scene.items[i + 2]);
    EXPECT_NEAR(page.px(left_tick.points[0]).y(), 630.0 - 140.0 * k, 1e-9);
    EXPECT_NEAR(page.px(left_tick.points[1]).x(), 84.0, 1e-9);
    const auto& left = std::get<Label>(scene.items[i + 3]);
    EXPECT_EQ(left.text, names[k]);
    EXPECT_NEAR(left.x + text_width(left.text, left.size), 79.0, 1e-9);
  }
  EXPECT_EQ(std::get<Label>(scene.items[21]).text, "u1");
  EXPECT_NEAR(std::get<Label>(scene.items[21]).x + 0.5 * text_width("u1", 18), 370.0, 1e-9);
  EXPECT_EQ(std::get<Label>(scene.items[22]).text, "u2");
}

// A title that fits is 20 px, centred; one too long is set smaller so that it spans the
// image less 10 px each side.
TEST(Title, CentredOrShrunkToFit) {
  Scene scene;
  Page page(scene, 960, 720);
  const SquareLayout l = square_layout(960, 720);
  title(page, l, 960, "abc");
  const auto& fits = std::get<Label>(scene.items[0]);
  EXPECT_EQ(fits.size, 20.0);
  EXPECT_DOUBLE_EQ(fits.x, 480.0 - 18.0);
  EXPECT_EQ(fits.y, 40.0);
  const std::string long_text(100, 'x');  // 1200 px at 20 px
  title(page, l, 960, long_text);
  const auto& shrunk = std::get<Label>(scene.items[1]);
  EXPECT_NEAR(shrunk.size, 20.0 * 940.0 / 1200.0, 1e-9);
  EXPECT_NEAR(shrunk.x, 10.0, 1e-9);
  EXPECT_NEAR(shrunk.x + text_width(long_text, shrunk.size), 950.0, 1e-9);
}

TEST(ObjectText, SpecAndMuAPointsFileByItsName) {
  EXPECT_EQ(object_text(*parse_object_spec("ellipse:4,2.5"), 0.3), "ellipse:4,2.5, \xce\xbc = 0.3");
  std::vector<Vec2> pts;
  for (int k = 0; k < 32; ++k)
    pts.push_back(Vec2(2 * std::cos(kTwoPi * k / 32), std::sin(kTwoPi * k / 32)));
  const auto spline = make_point_spline(pts, "/some/long/dir/egg.txt");
  EXPECT_EQ(object_text(*spline, 0.5), "points:egg.txt, \xce\xbc = 0.5");
}

// At s = 1 the legend starts at x 680, its first row's baseline at 90, 26 px a row: a swatch
// is the box [680, 710] × [y - 12, y + 2] outlined in ink, a line runs 680 to 710 at y - 5,
// the text starts at 720 in 14 px, a note at 680 in 12.6 px.
TEST(Legend, RowsInPixels) {
  Scene scene;
  Page page(scene, 960, 720);
  const SquareLayout l = square_layout(960, 720);
  page.fit(0, 960, 0, 720, 0, 960, 0, 720);  // a world unit a pixel, y up
  const Legend legend(page, l);
  EXPECT_DOUBLE_EQ(legend.top, 90.0);
  EXPECT_DOUBLE_EQ(legend.row, 26.0);
  legend.swatch(90, kRegionF23, "swatch");
  legend.line(116, kRegionF12, 2.5, "line");
  legend.note(142, "note");
  ASSERT_EQ(scene.items.size(), 5u);
  const auto& box = std::get<FilledPolygon>(scene.items[0]);
  EXPECT_TRUE(same(box.fill, kRegionF23));
  EXPECT_TRUE(same(box.outline, kFigureInk));
  EXPECT_TRUE(page.px(box.points[0]).isApprox(Vec2(680, 92)));
  EXPECT_TRUE(page.px(box.points[2]).isApprox(Vec2(710, 78)));
  const auto& t0 = std::get<Label>(scene.items[1]);
  EXPECT_EQ(t0.text, "swatch");
  EXPECT_EQ(t0.x, 720.0);
  EXPECT_EQ(t0.y, 90.0);
  EXPECT_EQ(t0.size, 14.0);
  const auto& line = std::get<Polyline>(scene.items[2]);
  EXPECT_TRUE(page.px(line.points[0]).isApprox(Vec2(680, 111)));
  EXPECT_TRUE(page.px(line.points[1]).isApprox(Vec2(710, 111)));
  EXPECT_EQ(std::get<Label>(scene.items[3]).x, 720.0);
  const auto& note = std::get<Label>(scene.items[4]);
  EXPECT_EQ(note.x, 680.0);
  EXPECT_NEAR(note.size, 12.6, 1e-12);
}

TEST(Fc2RegionEntries, ThePairsAndTheGaitTransition) {
  const auto e = fc2_region_entries();
  EXPECT_EQ(e[0].first, kPair12);
  EXPECT_EQ(e[0].second, "F\xe2\x82\x81\xe2\x82\x82: fingers 1, 2");
  EXPECT_EQ(e[1].first, kPair13);
  EXPECT_EQ(e[1].second, "F\xe2\x82\x81\xe2\x82\x83: fingers 1, 3");
  EXPECT_EQ(e[2].first, kPair23);
  EXPECT_EQ(e[2].second, "F\xe2\x82\x82\xe2\x82\x83: fingers 2, 3");
  EXPECT_EQ(e[3].first, kPair12 | kPair13);
  EXPECT_TRUE(same(atlas_cell_color(3, e[3].first), kRegionGait));
}

// Azimuth −55°, elevation 24°: e = (cos 24° cos 55°, −cos 24° sin 55°, sin 24°) towards the
// viewer, right = (sin 55°, cos 55°, 0), up = (−sin 24° cos 55°, sin 24° sin 55°, cos 24°):
// orthonormal, right × up = e.
TEST(Camera, C3ViewByHand) {
  const double a = 55.0 * kPi / 180.0, el = 24.0 * kPi / 180.0;
  const Camera& cam = c3_camera();
  EXPECT_TRUE(
      cam.e.isApprox(Vec3(std::cos(el) * std::cos(a), -std::cos(el) * std::sin(a), std::sin(el))));
  EXPECT_TRUE(cam.right.isApprox(Vec3(std::sin(a), std::cos(a), 0)));
  EXPECT_TRUE(
      cam.up.isApprox(Vec3(-std::sin(el) * std::cos(a), std::sin(el) * std::sin(a), std::cos(el))));
  EXPECT_TRUE(cam.right.cross(cam.up).isApprox(cam.e));
  EXPECT_NEAR(cam.right.dot(cam.up), 0.0, 1e-15);
  EXPECT_NEAR(cam.e.dot(cam.up), 0.0, 1e-15);
  EXPECT_TRUE(cam.project(Vec3(1, 0, 0)).isApprox(Vec2(std::sin(a), -std::sin(el) * std::cos(a))));
  EXPECT_TRUE(c3_project(Vec3(0, 0, 2)).isApprox(Vec2(0, 2 * std::cos(el))));
}

// A volume every cell of which has value v, N = n.
Atlas full(std::size_t n, std::uint8_t v) {
  Atlas a;
  a.shape = {n, n, n};
  a.cells.assign(n * n * n, v);
  return a;
}

// A solid cube of M³ voxels shows M² faces along each axis, 3 M² in all, each axis in its
// own shade. N = 32 is 3072 faces; a budget of 800 takes one cell in 2 (768 faces); a
// budget of 10 stops at M = 8 (192 faces) all the same. The 3 back edges come before the
// faces, the 9 other edges and 3 axes of 3 ticks (line, label) and a name after them.
TEST(VolumeBody, FacesOfASolidCubeByCounting) {
  const auto faces = [](std::size_t n, std::uint8_t v, std::size_t budget, float lighten,
                        AtlasFigure& fig) {
    AtlasFigureOptions opt;
    opt.max_faces = budget;
    Page page(fig.scene, 960, 720);
    volume_body(fig, page, square_layout(960, 720), full(n, v), opt, lighten);
    return fig.cells_end - fig.cells_begin;
  };
  AtlasFigure all;
  EXPECT_EQ(faces(32, kPair12, 8000, 0.0f, all), 3u * 32u * 32u);
  EXPECT_EQ(all.subsample, 1);
  EXPECT_EQ(all.cells_begin, 3u);
  EXPECT_EQ(all.scene.items.size() - all.cells_end, 9u + 3u * (3u * 2u + 1u));
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_TRUE(same(std::get<Polyline>(all.scene.items[k]).color, kBackEdge));

  AtlasFigure half;
  EXPECT_EQ(faces(32, kPair12 | kPair23, 800, 0.5f, half), 3u * 16u * 16u);
  EXPECT_EQ(half.subsample, 2);
  // The three shades of the gait colour, 0.80, 0.64 and 1 along u1, u2, u3, mixed halfway
  // with white: each on 16² faces.
  for (const float shade : {0.80f, 0.64f, 1.0f}) {
    const Color want = lightened(shaded(kRegionGait, shade), 0.5f);
    std::size_t n = 0;
    for (std::size_t k = half.cells_begin; k < half.cells_end; ++k)
      n += same(std::get<FilledPolygon>(half.scene.items[k]).fill, want, 1e-6f);
    EXPECT_EQ(n, 256u) << shade;
  }
  AtlasFigure floor;
  EXPECT_EQ(faces(16, kPair13, 10, 0.0f, floor), 3u * 8u * 8u);
  EXPECT_EQ(floor.subsample, 2);
  // FC-3 cells alone are not drawn.
  AtlasFigure triple;
  EXPECT_EQ(faces(8, kTriple, 8000, 0.0f, triple), 0u);
}

}  // namespace
}  // namespace fingergait::figures::internal
