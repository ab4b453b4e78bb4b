// Tests Fig. 7's drawing (figures/src/fig7_cspace.cpp) where cspace_figure_test does not
// look: a gait jump's dashes, 7 px long and 12 px apart, counted by hand from its length in
// pixels; the legend's rows for the kinds of piece present and only those, in their
// colours; the jump rows only when there is a jump; the start and end marks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/figures/cspace_figure.h"

namespace fingergait::figures {
namespace {

using render::Color;
using render::Disk;
using render::Label;
using render::Polyline;

sim::TrajectoryRow row(double t, unsigned touching, const Vec3& u) {
  sim::TrajectoryRow r;
  r.t = t;
  r.contacts.resize(3);
  for (int i = 0; i < 3; ++i) {
    r.contacts[static_cast<std::size_t>(i)].touching = (touching >> i) & 1u;
    r.contacts[static_cast<std::size_t>(i)].u = u[i];
  }
  return r;
}

const Atlas& empty_volume() {
  static const Atlas a = [] {
    Atlas x;
    x.shape = {8, 8, 8};
    x.cells.assign(512, 0);
    return x;
  }();
  return a;
}

// The index of the label with this text, or -1.
long label_index(const render::Scene& s, const std::string& text) {
  for (std::size_t k = 0; k < s.items.size(); ++k)
    if (const auto* l = std::get_if<Label>(&s.items[k]); l && l->text == text)
      return static_cast<long>(k);
  return -1;
}

// Rolling with all three fingers, then fingers 1 and 3 while finger 2 is lifted, then
// finger 2 placed at u2 = 4 (from 2): one jump.
std::vector<sim::TrajectoryRow> one_jump() {
  std::vector<sim::TrajectoryRow> rows;
  double t = 0;
  for (int k = 0; k < 6; ++k) rows.push_back(row(t++, 7u, Vec3(1 + 0.02 * k, 2, 3)));
  for (int k = 1; k <= 3; ++k) rows.push_back(row(t++, 5u, Vec3(1.1 + 0.02 * k, 0, 3)));
  for (int k = 0; k < 4; ++k) rows.push_back(row(t++, 7u, Vec3(1.16 + 0.02 * k, 4, 3)));
  return rows;
}

TEST(Fig7Cspace, AJumpsDashesAreSevenPixelsEveryTwelve) {
  const CspaceFigure f =
      cspace_figure(*parse_object_spec("circle:1"), 0.3, empty_volume(), one_jump());
  ASSERT_EQ(f.jumps.size(), 1u);
  const CspaceJump& j = f.jumps[0];
  const double scale = render::pixel_map(f.figure.scene.view, 960, 720).scale;
  const Vec2 a = c3_project(j.from), b = c3_project(j.to);
  const double len_px = (b - a).norm() * scale;
  ASSERT_GT(len_px, 30.0);
  ASSERT_EQ(j.dashes.size(), static_cast<std::size_t>(std::ceil(len_px / 12.0)));
  const Vec2 dir = (b - a).normalized();
  for (std::size_t k = 0; k < j.dashes.size(); ++k) {
    const auto& d = std::get<Polyline>(f.figure.scene.items[j.dashes[k]]);
    const double s0 = (d.points[0] - a).dot(dir) * scale, s1 = (d.points[1] - a).dot(dir) * scale;
    EXPECT_NEAR(s0, 12.0 * k, 1e-6) << k;
    EXPECT_NEAR(s1, std::min(12.0 * k + 7.0, len_px), 1e-6) << k;
    EXPECT_DOUBLE_EQ(d.width, 2.2);
  }
  // The hollow marker at the lift, the filled one at the new contact.
  const auto& lift = std::get<Disk>(f.figure.scene.items[j.markers[0]]);
  const auto& place = std::get<Disk>(f.figure.scene.items[j.markers[1]]);
  EXPECT_EQ(lift.fill.r, 1.0f);
  EXPECT_EQ(place.fill.r, place.outline.r);
  EXPECT_NEAR(lift.radius * scale, 3.2, 1e-9);
}

bool is(const Color& c, float r, float g, float b) { return c.r == r && c.g == g && c.b == b; }

TEST(Fig7Cspace, TheLegendNamesThePiecesPresentInTheirColours) {
  const CspaceFigure f =
      cspace_figure(*parse_object_spec("circle:1"), 0.3, empty_volume(), one_jump());
  const render::Scene& s = f.figure.scene;
  // All three (near black) and fingers 1, 3 (green) are present: their rows follow a line of
  // the piece's colour; the other kinds have no row.
  const long all = label_index(s, "fingers 1, 2, 3 in touch"),
             two = label_index(s, "fingers 1, 3 in touch");
  ASSERT_GT(all, 0);
  ASSERT_GT(two, all);
  EXPECT_TRUE(is(std::get<Polyline>(s.items[static_cast<std::size_t>(all - 1)]).color, 0.05f, 0.05f,
                 0.05f));
  EXPECT_TRUE(is(std::get<Polyline>(s.items[static_cast<std::size_t>(two - 1)]).color, 0.02f, 0.38f,
                 0.05f));
  EXPECT_EQ(label_index(s, "fingers 1, 2 in touch"), -1);
  EXPECT_EQ(label_index(s, "fingers 2, 3 in touch"), -1);
  EXPECT_EQ(label_index(s, "fewer in touch"), -1);
  EXPECT_GT(label_index(s, "gait: a finger moves"), two);
  EXPECT_GT(label_index(s, "lift \xe2\x97\x8b, new contact \xe2\x97\x8f"), two);
  EXPECT_GT(label_index(s, "N = 8"), 0);
  EXPECT_GT(label_index(s, "start"), 0);
  EXPECT_GT(label_index(s, "end"), 0);

  // Fingers 2 and 3 alone, no jump: their row (blue) only, and no jump rows.
  std::vector<sim::TrajectoryRow> rows;
  for (int k = 0; k < 5; ++k) rows.push_back(row(k, 6u, Vec3(0, 2 + 0.01 * k, 3 - 0.01 * k)));
  const CspaceFigure g = cspace_figure(*parse_object_spec("circle:1"), 0.3, empty_volume(), rows);
  const long blue = label_index(g.figure.scene, "fingers 2, 3 in touch");
  ASSERT_GT(blue, 0);
  EXPECT_TRUE(is(std::get<Polyline>(g.figure.scene.items[static_cast<std::size_t>(blue - 1)]).color,
                 0.08f, 0.14f, 0.62f));
  EXPECT_EQ(label_index(g.figure.scene, "fingers 1, 2, 3 in touch"), -1);
  EXPECT_EQ(label_index(g.figure.scene, "gait: a finger moves"), -1);
  // The start mark (hollow) on the path's first point, the end mark (filled) on its last.
  ASSERT_EQ(g.pieces.size(), 1u);
  bool start = false, end = false;
  for (const render::Item& item : g.figure.scene.items) {
    const auto* d = std::get_if<Disk>(&item);
    if (d == nullptr) continue;
    start |=
        (d->centre - c3_project(g.pieces[0].points.front())).norm() < 1e-12 && d->fill.r == 1.0f;
    end |= (d->centre - c3_project(g.pieces[0].points.back())).norm() < 1e-12 && d->fill.r == 0.0f;
  }
  EXPECT_TRUE(start);
  EXPECT_TRUE(end);
}

}  // namespace
}  // namespace fingergait::figures
