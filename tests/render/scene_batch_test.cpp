// Tests a scene's batch (render/src/scene_batch.h) on the CPU: its vertex counts by counting
// identities, its pixel positions through the view, its runs, labels, tiles and depth layers
// from batch to batch, and the item an error names.
#include "scene_batch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace fingergait::render::internal {
namespace {

constexpr Color kInk{0, 0, 0, 1};

// The world [0, 50]² on a 100 x 100 image: 2 px a unit, world (x, y) at pixel (2x, 100 - 2y).
Scene scene_of(std::vector<Item> items) {
  Scene s;
  s.view = View{0, 50, 0, 50};
  s.items = std::move(items);
  return s;
}

SceneBatch batched(const Scene& s) {
  SceneBatch b;
  batch_scene(s, pixel_map(s.view, 100, 100), 100, 100, b);
  return b;
}

std::vector<Vec2> pentagon(const Vec2& c, double r) {
  std::vector<Vec2> p;
  for (int k = 0; k < 5; ++k)
    p.push_back(c + r * Vec2(std::cos(0.4 * kPi * k), std::sin(0.4 * kPi * k)));
  return p;
}

double triangle_area_sum(const std::vector<Vertex>& v, std::size_t first, std::size_t last) {
  double sum = 0.0;
  for (std::size_t i = first; i + 2 < last; i += 3) {
    sum += 0.5 * std::abs((v[i + 1].x - v[i].x) * (v[i + 2].y - v[i].y) -
                          (v[i + 2].x - v[i].x) * (v[i + 1].y - v[i].y));
  }
  return sum;
}

// The sides of a disk of r px: the fewest (from 24) whose sagitta is within 0.05 px,
// counted here by hand.
int sides_for(double r_px) {
  int n = 24;
  while (r_px * (1.0 - std::cos(kPi / n)) > 0.05) ++n;
  return n;
}

// A filled n-gon is n - 2 triangles; its outline, thin enough (0.2 px) that every joint of
// the pentagon is mitred, one quad a side: 3 (n - 2) + 6 n vertices.
TEST(BatchScene, PolygonAndItsOutlineCountNMinusTwoTrianglesAndOneQuadASide) {
  FilledPolygon p;
  p.points = pentagon(Vec2(25, 25), 10);
  p.fill = Color{0.2f, 0.4f, 0.6f, 1};
  SceneBatch fill_only = batched(scene_of({p}));
  EXPECT_EQ(fill_only.vertices.size(), 3u * 3u);
  p.outline = kInk;
  p.outline_width = 0.2;
  const SceneBatch b = batched(scene_of({p}));
  ASSERT_EQ(b.vertices.size(), 3u * 3u + 6u * 5u);
  // Both opaque: one unblended run of them all.
  ASSERT_EQ(b.runs.size(), 1u);
  EXPECT_EQ(b.runs[0].count, 39);
  EXPECT_FALSE(b.runs[0].blend);
  // The fill's triangles at the points' pixels: world (x, y) at (2x, 100 - 2y).
  for (std::size_t i = 0; i < 9; ++i) {
    bool found = false;
    for (const Vec2& q : p.points)
      found |= std::abs(b.vertices[i].x - 2 * q.x()) < 1e-4 &&
               std::abs(b.vertices[i].y - (100 - 2 * q.y())) < 1e-4;
    EXPECT_TRUE(found) << "vertex " << i;
    EXPECT_EQ(b.vertices[i].b, 0.6f);
  }
  // Its area in pixels: 4 times the world pentagon's (5/2) r² sin 72°.
  EXPECT_NEAR(triangle_area_sum(b.vertices, 0, 9), 4 * 2.5 * 100 * std::sin(0.4 * kPi), 1e-3);
}

// A disk of radius 10 (20 px): n sides with the disk's area in pixels, π 20²; its outline
// (every joint turns 2π/n, mitred) one quad a side.
TEST(BatchScene, DiskIsANGonOfItsAreaAndItsOutlineOneQuadASide) {
  const int n = sides_for(20.0);
  const SceneBatch b = batched(scene_of({Disk{Vec2(20, 30), 10.0, kInk, kInk, 2.0}}));
  ASSERT_EQ(b.vertices.size(), 3u * (n - 2) + 6u * n);
  EXPECT_NEAR(triangle_area_sum(b.vertices, 0, 3 * (n - 2)), kPi * 400.0, 1e-3);
  // The fill about the centre's pixel (40, 40): its bounding box centred there to within the
  // sagitta.
  float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
  for (std::size_t i = 0; i < 3u * (n - 2); ++i) {
    x0 = std::min(x0, b.vertices[i].x), x1 = std::max(x1, b.vertices[i].x);
    y0 = std::min(y0, b.vertices[i].y), y1 = std::max(y1, b.vertices[i].y);
  }
  EXPECT_NEAR(0.5 * (x0 + x1), 40.0, 0.1);
  EXPECT_NEAR(0.5 * (y0 + y1), 40.0, 0.1);
  EXPECT_NEAR(x1 - x0, 40.0, 0.5);
}

// What draws nothing adds no vertices and no run: alpha 0, width 0, radius 0, fewer than
// three points for a fill (a two-point outline is still a stroke), and labels.
TEST(BatchScene, EmptyShapesAddNothing) {
  const Vec2 a(5, 5), b(20, 5);
  FilledPolygon two;
  two.points = {a, b};
  two.fill = kInk;
  EXPECT_TRUE(batched(scene_of({two})).vertices.empty());
  two.outline = kInk;
  two.outline_width = 1.0;
  EXPECT_EQ(batched(scene_of({two})).vertices.size(), 6u);
  const SceneBatch none =
      batched(scene_of({Polyline{{a, b}, Color{0, 0, 0, 0}, 3.0, false},
                        Polyline{{a, b}, kInk, 0.0, false}, Disk{a, 0.0, kInk, kInk, 1.0},
                        Disk{a, 3.0, Color{1, 0, 0, 0}, {}, 0.0}, Label{10, 10, "x", 12, kInk}}));
  EXPECT_TRUE(none.vertices.empty());
  EXPECT_TRUE(none.runs.empty());
  EXPECT_TRUE(none.rects.empty());
}

// Runs change with blending: opaque, translucent, opaque are three runs of consecutive
// vertices that add up to all of them.
TEST(BatchScene, RunsFollowTheItemsState) {
  const SceneBatch b = batched(scene_of({Polyline{{Vec2(1, 1), Vec2(10, 1)}, kInk, 2.0, false},
                                         Disk{Vec2(25, 25), 5.0, Color{1, 0, 0, 0.5f}, {}, 0.0},
                                         Polyline{{Vec2(1, 9), Vec2(10, 9)}, kInk, 2.0, false}}));
  ASSERT_EQ(b.runs.size(), 3u);
  EXPECT_FALSE(b.runs[0].blend);
  EXPECT_TRUE(b.runs[1].blend);
  EXPECT_FALSE(b.runs[1].depth);  // a fill: no depth test
  EXPECT_FALSE(b.runs[2].blend);
  int next = 0;
  for (const internal::Run& r : b.runs) {
    EXPECT_EQ(r.first, next);
    next += r.count;
  }
  EXPECT_EQ(next, static_cast<int>(b.vertices.size()));
  EXPECT_EQ(b.runs[0].count, 6);
  EXPECT_EQ(b.runs[2].count, 6);
  EXPECT_EQ(b.runs[1].count, 3 * (sides_for(10.0) - 2));
}

// Labels are kept, in order, as pointers into the scene; they add no triangles.
TEST(BatchScene, LabelsPointIntoTheSceneInOrder) {
  const Scene s = scene_of({Label{1, 2, "first", 10, kInk}, Disk{Vec2(5, 5), 1.0, kInk, {}, 0.0},
                            Label{3, 4, "second", 12, kInk}});
  const SceneBatch b = batched(s);
  ASSERT_EQ(b.labels.size(), 2u);
  EXPECT_EQ(b.labels[0], &std::get<Label>(s.items[0]));
  EXPECT_EQ(b.labels[1], &std::get<Label>(s.items[2]));
}

// Each batch starts afresh (vertices, runs, labels, tiles), except the depth layer, which
// carries on: three translucent strokes take layers 1-3, the next batch's 4-6.
TEST(BatchScene, EachBatchStartsAfreshButTheLayersCarryOn) {
  const Color glass{0, 0, 1, 0.5f};
  const Scene strokes =
      scene_of({Polyline{{Vec2(2, 2), Vec2(8, 2)}, glass, 2.0, false},
                Polyline{{Vec2(2, 4), Vec2(8, 4)}, glass, 2.0, false},
                Polyline{{Vec2(2, 6), Vec2(8, 6)}, glass, 2.0, false}, Label{1, 1, "x", 10, kInk}});
  SceneBatch b;
  const PixelMap map = pixel_map(strokes.view, 100, 100);
  batch_scene(strokes, map, 100, 100, b);
  EXPECT_EQ(b.layer, 3);
  EXPECT_EQ(b.vertices.size(), 18u);
  // World y 2 to 6 at rows 96 to 88, columns 4 to 16; width 2 and the mask's pixel make
  // rows 86 to 98 and columns 2 to 18: tiles (0, 2) and (0, 3), the last cut at row 100.
  ASSERT_EQ(b.rects.size(), 1u);
  EXPECT_EQ(b.rects[0].x0, 0);
  EXPECT_EQ(b.rects[0].y0, 64);
  EXPECT_EQ(b.rects[0].x1, 32);
  EXPECT_EQ(b.rects[0].y1, 100);
  batch_scene(strokes, map, 100, 100, b);
  EXPECT_EQ(b.layer, 6);
  EXPECT_EQ(b.vertices.size(), 18u);
  EXPECT_EQ(b.labels.size(), 1u);
  EXPECT_EQ(b.vertices.front().z, 1.0f - 4 * 0x1p-19f);
  EXPECT_EQ(b.vertices.back().z, 1.0f - 6 * 0x1p-19f);
  // An empty scene leaves nothing of the last.
  batch_scene(scene_of({}), map, 100, 100, b);
  EXPECT_TRUE(b.vertices.empty());
  EXPECT_TRUE(b.runs.empty());
  EXPECT_TRUE(b.labels.empty());
  EXPECT_TRUE(b.rects.empty());
  EXPECT_EQ(b.layer, 6);
}

// The error names the item by its index and kind.
void expect_names(const Scene& s, const std::string& what) {
  try {
    batched(s);
    ADD_FAILURE() << "no error for " << what;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(BatchScene, AnErrorNamesTheItem) {
  const Polyline fine{{Vec2(1, 1), Vec2(2, 2)}, kInk, 1.0, false};
  expect_names(scene_of({fine, Disk{Vec2(5, 5), -1.0, kInk, {}, 0.0}}), "item 1 (Disk)");
  expect_names(scene_of({fine, fine, Polyline{{Vec2(1, 1), Vec2(INFINITY, 1)}, kInk, 1.0, false}}),
               "item 2 (Polyline)");
  FilledPolygon p{{Vec2(1, 1), Vec2(2, 1), Vec2(2, 2)}, kInk, kInk, NAN};
  expect_names(scene_of({p}), "item 0 (FilledPolygon)");
  expect_names(scene_of({fine, Label{0, 0, "x", 10, Color{0, NAN, 0, 1}}}), "item 1 (Label)");
  // 1e7 px from the image: at 2 px a unit, 5e6 units.
  expect_names(scene_of({Polyline{{Vec2(0, 0), Vec2(5.1e6, 0)}, kInk, 1.0, false}}), "1e7 px");
  expect_names(scene_of({Disk{Vec2(0, 0), 5.1e6, kInk, {}, 0.0}}), "1e7 px");
  EXPECT_NO_THROW(batched(scene_of({Polyline{{Vec2(0, 0), Vec2(4.9e6, 0)}, kInk, 1.0, false}})));
}

TEST(Finite, EveryComponent) {
  EXPECT_TRUE(finite(Vec2(1, -1e300)));
  EXPECT_FALSE(finite(Vec2(NAN, 0)));
  EXPECT_FALSE(finite(Vec2(0, -INFINITY)));
  EXPECT_TRUE(finite(Color{0, 1, 2, 3}));
  EXPECT_FALSE(finite(Color{0, 0, 0, NAN}));
  EXPECT_FALSE(finite(Color{0, INFINITY, 0, 1}));
}

}  // namespace
}  // namespace fingergait::render::internal
