// Tests Fig. 7 (cspace_figure.h): the contact path in C3 over an atlas, its pieces, gait jumps,
// wraps round the torus, title, magnified rolls, and the pixels where the path is projected.
#include "fingergait/figures/cspace_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/atlas.h"
#include "fingergait/core/curve.h"
#include "fingergait/render/renderer.h"

namespace fingergait::figures {
namespace {

using render::Disk;
using render::ImageRgba8;
using render::Item;
using render::Label;
using render::pixel_map;
using render::PixelMap;
using render::Polyline;
using render::Renderer;
using render::RendererOptions;
using render::View;

// The three-finger volume of `curve` at μ 0.3 and resolution n.
Atlas volume(const Curve& curve, int n) {
  AtlasRequest req;
  req.fingers = 3;
  req.res = n;
  return compute_atlas(curve, 0.3, req);
}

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

const std::shared_ptr<const Curve>& ellipse() {
  static const std::shared_ptr<const Curve> c = parse_object_spec("ellipse:4,2.5");
  return c;
}

// The ellipse's atlas at N = 16: the voxels are not looked at here.
const Atlas& small_atlas() {
  static const Atlas a = volume(*ellipse(), 16);
  return a;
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
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, small_atlas(), rows);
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
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, small_atlas(), rows);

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
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, small_atlas(), rows);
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
  CspaceOptions opt;
  opt.width = 640;
  opt.height = 480;
  const CspaceFigure f = cspace_figure(*egg, 0.3, volume(*egg, 16), rows, opt);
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
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, small_atlas(), rows);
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
  EXPECT_THROW(cspace_figure(*ellipse(), 0.3, small_atlas(), rows), std::invalid_argument);
  EXPECT_THROW(cspace_figure(*ellipse(), 0.3, small_atlas(), {}), std::invalid_argument);
}

TEST(CspaceFigure, RejectsAnAtlasThatIsNotAVolume) {
  const std::vector<sim::TrajectoryRow> rows{path_row(0, 7u, Vec3(1, 2, 3))};
  AtlasRequest req;
  req.fingers = 3;
  req.res = 16;
  req.slice_u3 = 1.0;
  EXPECT_THROW(cspace_figure(*ellipse(), 0.3, compute_atlas(*ellipse(), 0.3, req), rows),
               std::invalid_argument);
  req.fingers = 2;
  req.slice_u3.reset();
  EXPECT_THROW(cspace_figure(*ellipse(), 0.3, compute_atlas(*ellipse(), 0.3, req), rows),
               std::invalid_argument);
  EXPECT_THROW(cspace_figure(*ellipse(), 0.3, Atlas{}, rows), std::invalid_argument);
}

TEST(CspaceFigureDrawn, ThePathIsDarkWhereItIsProjected) {
  std::vector<sim::TrajectoryRow> rows;
  for (int k = 0; k <= 40; ++k)
    rows.push_back(path_row(k, 7u, Vec3(0.5 + 0.1 * k, 1.5 + 0.05 * k, 2.0 + 0.08 * k)));
  const CspaceFigure f = cspace_figure(*ellipse(), 0.3, volume(*ellipse(), kCspaceAtlasRes), rows);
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
}  // namespace fingergait::figures
