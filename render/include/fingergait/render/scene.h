// An abstract 2-D scene: what a frame shows, in world units, with no reference to how it
// was computed. Built by fingergait::figures from a run's state (figures/frame_scene.h) or
// from data (the C-space figures); drawn by the renderer (renderer.h). Like MuJoCo's split of
// mjv_ (build a scene) from mjr_ (draw it).
//
// Coordinates: world units, y up. The view maps the world rectangle [x_min, x_max] ×
// [y_min, y_max] onto the image, preserving the aspect ratio (the rectangle is widened in
// one direction to fit) and centred. Text is placed in pixels from the image's top-left.
// Items are drawn in order: later items cover earlier ones.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/types.h"

namespace fingergait::render {

struct Color {
  float r = 0.0f, g = 0.0f, b = 0.0f, a = 1.0f;
};

// A filled polygon (convex or star-shaped about its first vertex), optionally outlined.
struct FilledPolygon {
  std::vector<Vec2> points;
  Color fill;
  Color outline{0, 0, 0, 0};   // alpha 0: no outline
  double outline_width = 0.0;  // in pixels
};

// An open (or, with closed = true, closed) polyline of the given width in pixels.
struct Polyline {
  std::vector<Vec2> points;
  Color color;
  double width = 1.0;  // pixels
  bool closed = false;
};

struct Disk {
  Vec2 centre = Vec2::Zero();
  double radius = 1.0;  // world units
  Color fill;
  Color outline{0, 0, 0, 0};
  double outline_width = 0.0;  // pixels
};

// Text at a pixel position (the left end of its baseline), height in pixels.
struct Label {
  double x = 0.0, y = 0.0;
  std::string text;
  double size = 16.0;
  Color color;
};

using Item = std::variant<FilledPolygon, Polyline, Disk, Label>;

struct View {
  double x_min = -1.0, x_max = 1.0, y_min = -1.0, y_max = 1.0;
};

struct Scene {
  View view;
  Color background{1, 1, 1, 1};
  std::vector<Item> items;
};

// The affine map from world coordinates to pixel coordinates (x right, y down, pixel
// centres at half-integers) that the renderer uses for a view and an image size.
struct PixelMap {
  double scale = 1.0;         // pixels per world unit
  double x0 = 0.0, y0 = 0.0;  // pixel position of the world origin
  Vec2 to_pixel(const Vec2& p) const { return Vec2(x0 + scale * p.x(), y0 - scale * p.y()); }
  // The inverse: the world point at a pixel position.
  Vec2 to_world(const Vec2& p_px) const {
    return Vec2((p_px.x() - x0) / scale, (y0 - p_px.y()) / scale);
  }
};
// scale = min(width / (x_max - x_min), height / (y_max - y_min)); the view's centre maps to
// the image's centre (width / 2, height / 2), so the view's edges in the limiting direction
// fall on the image's edges. Throws std::invalid_argument for a size < 1, a non-finite
// bound or an empty view (x_max <= x_min or y_max <= y_min).
PixelMap pixel_map(const View& view, int width, int height);

}  // namespace fingergait::render
