// A scene turned into what one frame draws (private to fingergait::render): its items
// checked, mapped to pixels and tessellated into one vertex array of runs, the tiles they
// touch, and its labels, which are drawn afterwards on the CPU.
#pragma once

#include <vector>

#include "fingergait/render/scene.h"
#include "tessellator.h"

namespace fingergait::render::internal {

// Reused every frame: the scene's triangles and draw calls, the tiles they touch, pixel-space
// scratch and the labels.
struct SceneBatch {
  std::vector<Vertex> vertices;
  std::vector<Run> runs;
  TileMask mask;
  std::vector<Rect> rects;  // the touched tiles (mask.rects)
  std::vector<Vec2> scratch;
  std::vector<const Label*> labels;  // into the scene last batched

  // The depth buffer is cleared once and then only when the layers run out: each frame's
  // layers continue the last frame's, nearer than anything left in the buffer, so the
  // buffer needs no clearing per frame and the image does not depend on where they start.
  int layer = 0;
};

// True when every coordinate (component) is finite.
bool finite(const Vec2& p);
bool finite(const Color& c);

// Fills `batch` with the scene's shapes in order, in pixels through `map`, for a width x height
// image (the touched tiles' rectangles included). Throws std::invalid_argument naming the
// item for a non-finite number, a negative width or radius, or a point more than 1e7 px
// outside the image.
void batch_scene(const Scene& scene, const PixelMap& map, int width, int height, SceneBatch& batch);

}  // namespace fingergait::render::internal
