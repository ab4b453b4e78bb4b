// Tests Fig. 6's own part (figures/src/fig6_volume.cpp): the title, the legend's four
// FC-2 rows in their colours, and the note on how the cells were sampled (every cell, or
// one in k along each axis, with N), over hand-made volumes.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <variant>

#include "fingergait/core/curve.h"
#include "fingergait/figures/atlas_figure.h"

namespace fingergait::figures {
namespace {

using render::Label;

bool has_label(const render::Scene& s, const std::string& text) {
  for (const render::Item& item : s.items)
    if (const auto* l = std::get_if<Label>(&item); l && l->text == text) return true;
  return false;
}

AtlasFigure volume(std::size_t n, std::uint8_t v, std::size_t max_faces) {
  AtlasRequest req;
  req.fingers = 3;
  req.res = static_cast<int>(n);
  Atlas atlas;
  atlas.shape = {n, n, n};
  atlas.cells.assign(n * n * n, v);
  AtlasFigureOptions opt;
  opt.max_faces = max_faces;
  return atlas_figure(*parse_object_spec("circle:1"), 0.25, req, atlas, opt);
}

TEST(Fig6Volume, TitleLegendAndTheSamplingNote) {
  // 8³ cells of F12: 192 faces, within the budget, every cell drawn.
  const AtlasFigure every = volume(8, kPair12, 8000);
  EXPECT_EQ(every.subsample, 1);
  EXPECT_TRUE(has_label(
      every.scene, "FC-2 contact regions in C\xe2\x82\x83 \xe2\x80\x94 circle:1, \xce\xbc = 0.25"));
  EXPECT_TRUE(has_label(every.scene, "every cell drawn"));
  EXPECT_TRUE(has_label(every.scene, "N = 8, FC-3 cells not shown"));
  for (const char* row :
       {"F\xe2\x82\x81\xe2\x82\x82: fingers 1, 2", "F\xe2\x82\x81\xe2\x82\x83: fingers 1, 3",
        "F\xe2\x82\x82\xe2\x82\x83: fingers 2, 3", "two FC-2 sets (gait transition)"})
    EXPECT_TRUE(has_label(every.scene, row)) << row;
  EXPECT_FALSE(has_label(every.scene, "one cell in 2 along each axis"));
  // 24³ solid: 3 · 24² = 1728 faces, over a budget of 500; one cell in 2 gives 3 · 12² = 432,
  // within it.
  const AtlasFigure coarse = volume(24, kPair23, 500);
  EXPECT_EQ(coarse.subsample, 2);
  EXPECT_EQ(coarse.cells_end - coarse.cells_begin, 432u);
  EXPECT_TRUE(has_label(coarse.scene, "one cell in 2 along each axis"));
  EXPECT_TRUE(has_label(coarse.scene, "N = 24, FC-3 cells not shown"));
  EXPECT_FALSE(has_label(coarse.scene, "every cell drawn"));
}

}  // namespace
}  // namespace fingergait::figures
