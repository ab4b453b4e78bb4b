// Tests Fig. 4's own part (figures/src/fig4_slice.cpp): the title naming the slice, the
// legend's five region types in their colours at the legend's rows, and its note; over a
// hand-made slice whose one cell of each value is one rectangle in its colour.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/figures/atlas_figure.h"

namespace fingergait::figures {
namespace {

using render::Color;
using render::FilledPolygon;
using render::Label;

bool same(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

const Label* find_label(const render::Scene& s, const std::string& text) {
  for (const render::Item& item : s.items)
    if (const auto* l = std::get_if<Label>(&item); l && l->text == text) return l;
  return nullptr;
}

TEST(Fig4Slice, TitleLegendAndNote) {
  AtlasRequest req;
  req.fingers = 3;
  req.res = 4;
  req.slice_u3 = 1.25;
  Atlas atlas;
  atlas.shape = {4, 4};
  atlas.cells.assign(16, 0);
  atlas.cells[0] = kPair12;
  atlas.cells[5] = kTriple;
  atlas.cells[10] = kPair13 | kPair23;
  const auto curve = parse_object_spec("ellipse:4,2.5");
  const AtlasFigure fig = atlas_figure(*curve, 0.3, req, atlas);
  // The cells: one rectangle each, in F12's, F123's and the gait transition's colour.
  ASSERT_EQ(fig.cells_end - fig.cells_begin, 3u);
  const Color want[] = {kRegionF12, kRegionF123, kRegionGait};
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_TRUE(same(std::get<FilledPolygon>(fig.scene.items[fig.cells_begin + k]).fill, want[k]))
        << k;

  EXPECT_NE(find_label(
                fig.scene,
                "C\xe2\x82\x83 at u\xe2\x82\x83 = 1.25 \xe2\x80\x94 ellipse:4,2.5, \xce\xbc = 0.3"),
            nullptr);
  // Five rows from the baseline 90, 26 px apart (the 960 x 720 layout), text at x 720, each
  // after its swatch in the region's colour.
  const std::vector<std::pair<std::string, Color>> rows{
      {"F\xe2\x82\x81\xe2\x82\x82: fingers 1, 2 (FC-2)", kRegionF12},
      {"F\xe2\x82\x81\xe2\x82\x83: fingers 1, 3 (FC-2)", kRegionF13},
      {"F\xe2\x82\x82\xe2\x82\x83: fingers 2, 3 (FC-2)", kRegionF23},
      {"F\xe2\x82\x81\xe2\x82\x82\xe2\x82\x83: FC-3, no pair", kRegionF123},
      {"two FC-2 sets (gait transition)", kRegionGait}};
  const render::PixelMap map = render::pixel_map(fig.scene.view, fig.width, fig.height);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Label* l = find_label(fig.scene, rows[k].first);
    ASSERT_NE(l, nullptr) << rows[k].first;
    EXPECT_DOUBLE_EQ(l->x, 720.0);
    EXPECT_DOUBLE_EQ(l->y, 90.0 + 26.0 * k);
    // The item before the text is its swatch: [680, 710] across, from 12 px above the
    // baseline to 2 px below.
    const auto index = static_cast<std::size_t>(
        std::find_if(fig.scene.items.begin(), fig.scene.items.end(),
                     [&](const render::Item& i) { return std::get_if<Label>(&i) == l; }) -
        fig.scene.items.begin());
    const auto& swatch = std::get<FilledPolygon>(fig.scene.items[index - 1]);
    EXPECT_TRUE(same(swatch.fill, rows[k].second)) << rows[k].first;
    const Vec2 corner = map.to_pixel(swatch.points[0]);
    EXPECT_NEAR(corner.x(), 680.0, 1e-9);
    EXPECT_NEAR(corner.y(), 90.0 + 26.0 * k + 2.0, 1e-9);
  }
  const Label* note = find_label(fig.scene, "white: not force-closure, or");
  ASSERT_NE(note, nullptr);
  EXPECT_NEAR(note->y, 90.0 + 5 * 26.0 + 0.6 * 26.0, 1e-9);
  const Label* note2 = find_label(fig.scene, "two contacts coincide");
  ASSERT_NE(note2, nullptr);
  EXPECT_NEAR(note2->y, note->y + 0.9 * 26.0, 1e-9);
}

}  // namespace
}  // namespace fingergait::figures
