// Shapes in pixels turned into triangles (private to fingergait::render): the vertex format,
// the draw calls (runs) the triangles are split into by GL state, the tiles of the image
// they touch, and the tessellation of polygons, disks and strokes (renderer.h states it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fingergait/core/types.h"
#include "fingergait/render/scene.h"

namespace fingergait::render::internal {

// One vertex: pixel position, NDC depth of its layer, straight-alpha colour.
struct Vertex {
  float x, y, z;
  float r, g, b, a;
};
static_assert(sizeof(Vertex) == 7 * sizeof(float));

// Depth layers between clears of the depth buffer: layer k (from 1) sits at NDC depth
// 1 - k 2^-19, exact in float and 2^-20 apart in window depth, 16 steps of the 24-bit
// depth buffer.
constexpr int kLayersPerBatch = 1 << 19;
constexpr double kLayerStep = 1.0 / (1 << 19);
constexpr int kMaxSegments = 4096;
constexpr double kJoinTolerance = 0.05;  // pixels
constexpr double kDiskTolerance = 0.05;  // pixels

// Each component clamped to [0, 1].
Color clamped(const Color& c);

// Sides of the polygon that stands for a disk of radius r pixels: at least 24 (at most
// kMaxSegments), and enough that each side's sagitta r (1 - cos(π/n)) is at most
// kDiskTolerance px.
int disk_segments(double r_px);

// True for a convex polygon that winds once (collinear vertices allowed): every turn
// cross(e_i, e_i+1) of one sign (or ~0) and the turns summing to ±2π.
bool is_convex(const std::vector<Vec2>& p);

// Pixel rectangle [x0, x1) × [y0, y1), rows from the image's top (which is GL's row 0).
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Which kTile × kTile tiles of the image the scene's triangles touch (by bounding box,
// grown by a pixel): only those are resolved out of the multisampled buffer (its resolve
// costs llvmpipe about 6 ns a pixel) and read back; the rest of the image is the background.
class TileMask {
 public:
  static constexpr int kTile = 32;

  // No tile touched, for an image of this size.
  void reset(int width, int height);

  // The tiles the box [x_min, x_max] × [y_min, y_max], grown by a pixel, touches.
  void mark(double x_min, double y_min, double x_max, double y_max);

  // The dirty tiles as rectangles: runs along each row of tiles, each extending the
  // rectangle above it when that spans the same columns.
  void rects(std::vector<Rect>& out);

 private:
  int tile(double v, int n) const;

  int width_ = 0, height_ = 0, nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> dirty_;
  std::vector<Rect> open_, next_;
};

// One draw call: a range of vertices and the state it is drawn with.
struct Run {
  int first = 0;
  int count = 0;
  bool blend = false;        // translucent: "over" blending (opaque shapes just replace)
  bool depth = false;        // a translucent stroke: its own depth layer, the test GL_LESS
  bool clear_depth = false;  // the layers start again
};

// Turns shapes (in pixels) into triangles in one vertex array, split into runs of draw
// calls by state. Opaque shapes are drawn without blending (the same result, cheaper in
// llvmpipe). A translucent fill's triangles never overlap, so it blends without the depth
// test. A translucent stroke's quads and joins do overlap, so each such stroke gets a depth
// layer nearer than the last and the depth test GL_LESS: its triangles touch each sample
// once, so it blends once. Shapes are drawn in order, later ones covering earlier ones.
class Tessellator {
 public:
  // `layer` is the last depth layer used; it carries over from frame to frame (see
  // SceneBatch, scene_batch.h).
  Tessellator(std::vector<Vertex>& out, std::vector<Run>& runs, TileMask& mask, int& layer)
      : out_(out), runs_(runs), mask_(mask), layer_(layer) {}

  // Starts a shape in this colour, a stroke when `stroke`; returns false (and the shape is
  // skipped) for alpha 0.
  bool begin(const Color& colour, bool stroke);

  // Vertices written since the last call go to the open run.
  void end();

  void triangle(const Vec2& a, const Vec2& b, const Vec2& c);

  // A filled polygon: convex ones by recursive bisection (well-shaped triangles, which
  // llvmpipe rasterises much faster than a fan's slivers), others as the contract's fan
  // from vertex 0.
  void polygon(const std::vector<Vec2>& p);

  // A polygon of n vertices around c whose area is π r² (its circumradius is enlarged
  // by sqrt(2π / (n sin(2π/n))) over r), written into ring.
  static void circle(const Vec2& c, double r, int n, std::vector<Vec2>& ring);

  // A stroke of the given width with butt ends. At a joint that turns little (the miter
  // overshoots the round join by at most kJoinTolerance px, and its inner corner stays
  // within half of each segment) the two quads meet at the miter; elsewhere each segment
  // ends square and a round wedge, an arc within kJoinTolerance px of the circle of
  // radius w/2, fills the gap on the outer side of the turn.
  void stroke(const std::vector<Vec2>& points, double width, bool closed);

 private:
  // The stroke's steps: its points without repeats (into pts_), each segment's direction
  // and length, each joint's turn and miter, the quads, the round joins.
  void distinct_points(const std::vector<Vec2>& points, bool closed);
  void segment_directions(std::size_t segments);
  void joints(std::size_t segments, bool loop, double h);
  void quads(std::size_t segments, double h);
  void round_joins(std::size_t segments, double h);

  // The triangles of the convex chain p[i..j] (indices mod n) closed by the chord i–j.
  void bisect(const std::vector<Vec2>& p, int i, int j);

  void vertex(const Vec2& p);

  static Vec2 left_normal(const Vec2& d) { return Vec2(-d.y(), d.x()); }

  std::vector<Vertex>& out_;
  std::vector<Run>& runs_;
  TileMask& mask_;
  std::vector<Vec2> pts_;
  std::vector<Vec2> dirs_;
  std::vector<double> lengths_;
  std::vector<double> turns_;
  std::vector<std::uint8_t> mitred_;
  std::vector<Vec2> offsets_;
  int& layer_;
  float z_ = 0.0f;
  Color colour_;
};

}  // namespace fingergait::render::internal
