// Tests Fig. 2's own part (figures/src/fig2_two_fingers.cpp) beyond atlas_figure_test's
// contours: each FC-curve drawn through a subset of its contour's points, both ends kept,
// within 0.2 px of every point it drops (straight lines, the disk's, through their two ends
// alone); the legend's equations written out by hand; title and notes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/figures/atlas_figure.h"

namespace fingergait::figures {
namespace {

using render::Label;
using render::Polyline;

bool has_label(const render::Scene& s, const std::string& text) {
  for (const render::Item& item : s.items)
    if (const auto* l = std::get_if<Label>(&item); l && l->text == text) return true;
  return false;
}

AtlasFigure two_finger(const std::string& spec, double mu) {
  AtlasRequest req;
  req.fingers = 2;
  req.res = 8;
  Atlas atlas;
  atlas.shape = {8, 8};
  atlas.cells.assign(64, 0);
  AtlasFigureOptions opt;
  opt.curve_grid = 256;
  return atlas_figure(*parse_object_spec(spec), mu, req, atlas, opt);
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t =
      d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// The drawn polylines follow the cells, one per contour polyline, curve by curve; each is
// a subsequence of its contour's points with the same ends, and every contour point is
// within 0.2 px of it.
void expect_simplified(const AtlasFigure& fig, bool straight) {
  const double px = render::pixel_map(fig.scene.view, fig.width, fig.height).scale;
  std::size_t item = fig.cells_end, lines = 0;
  for (const FcCurve& c : fig.curves) {
    for (const std::vector<Vec2>& contour : c.polylines) {
      const auto* drawn = std::get_if<Polyline>(&fig.scene.items[item++]);
      ASSERT_NE(drawn, nullptr);
      EXPECT_TRUE(drawn->color.r == c.color.r && drawn->color.g == c.color.g);
      const std::vector<Vec2>& p = drawn->points;
      ASSERT_GE(p.size(), 2u);
      EXPECT_EQ(p.front(), contour.front());
      EXPECT_EQ(p.back(), contour.back());
      if (straight) {
        EXPECT_EQ(p.size(), 2u) << c.legend;
      }
      // A subsequence: each drawn point found in order among the contour's.
      std::size_t at = 0;
      for (const Vec2& q : p) {
        while (at < contour.size() && contour[at] != q) ++at;
        ASSERT_LT(at, contour.size()) << "a drawn point that is not the contour's";
      }
      for (const Vec2& q : contour) {
        double d = 1e300;
        for (std::size_t k = 0; k + 1 < p.size(); ++k)
          d = std::min(d, distance_to_segment(q, p[k], p[k + 1]));
        EXPECT_LE(d * px, 0.2 + 1e-9) << c.legend;
      }
      ++lines;
    }
  }
  EXPECT_GT(lines, 0u);
}

TEST(Fig2TwoFingers, CurvesDrawnThroughTheFewestPointsWithinAFifthOfAPixel) {
  expect_simplified(two_finger("circle:1", 0.3), true);
  const AtlasFigure ellipse = two_finger("ellipse:4,2.5", 0.3);
  expect_simplified(ellipse, false);
  std::size_t contour = 0, drawn = 0;
  for (std::size_t k = 0; k < ellipse.curves.size(); ++k) {
    for (const auto& line : ellipse.curves[k].polylines) contour += line.size();
  }
  for (std::size_t i = ellipse.cells_end; i < ellipse.scene.items.size(); ++i) {
    if (const auto* p = std::get_if<Polyline>(&ellipse.scene.items[i]); p && p->width == 1.6)
      drawn += p->points.size();
  }
  EXPECT_LT(drawn, contour / 2);  // far fewer points
}

// The four FC-surfaces of C2 in their order of column triples (w1+, w1-, w2+, w2-):
// (0 1 2) = eq. 4.1 at contacts 1, 2; (0 1 3) = 4.2 at 1, 2; (0 2 3) = 4.1 at 2, 1;
// (1 2 3) = 4.2 at 2, 1.
TEST(Fig2TwoFingers, LegendWritesEachCurvesEquation) {
  const AtlasFigure fig = two_finger("circle:1", 0.3);
  const std::string w1 = "w\xe2\x82\x81", w2 = "w\xe2\x82\x82", plus = "\xe2\x81\xba",
                    minus = "\xe2\x81\xbb";
  const std::string times = " \xc3\x97 ", dot = "\xc2\xb7";
  const std::vector<std::string> want{
      "(" + w1 + plus + times + w1 + minus + ")" + dot + w2 + plus + " = 0   (4.1)",
      "(" + w1 + plus + times + w1 + minus + ")" + dot + w2 + minus + " = 0   (4.2)",
      "(" + w2 + plus + times + w2 + minus + ")" + dot + w1 + plus + " = 0   (4.1)",
      "(" + w2 + plus + times + w2 + minus + ")" + dot + w1 + minus + " = 0   (4.2)"};
  ASSERT_EQ(fig.curves.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(fig.curves[k].legend, want[k]);
    EXPECT_TRUE(has_label(fig.scene, want[k])) << want[k];
  }
  EXPECT_TRUE(
      has_label(fig.scene,
                "FC-curves and FC-regions in C\xe2\x82\x82 \xe2\x80\x94 circle:1, \xce\xbc = 0.3"));
  EXPECT_TRUE(has_label(fig.scene, "force-closure (FC-region)"));
  EXPECT_TRUE(has_label(fig.scene, "C\xe2\x82\x82 is the torus: opposite"));
  EXPECT_TRUE(has_label(fig.scene, "edges of the square are one."));
}

}  // namespace
}  // namespace fingergait::figures
