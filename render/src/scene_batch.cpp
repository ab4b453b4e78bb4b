// A scene turned into what one frame draws: the contract checks on its items and their
// tessellation, item by item (scene_batch.h).
#include "scene_batch.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <variant>

namespace fingergait::render::internal {
namespace {

// Pixel coordinates beyond this are refused: float vertices lose whole pixels there.
constexpr double kMaxPixel = 1e7;

// Contract checks on the scene's numbers.
[[noreturn]] void bad_item(std::size_t index, const char* kind, const std::string& what) {
  throw std::invalid_argument("Renderer::draw: item " + std::to_string(index) + " (" + kind +
                              "): " + what);
}

void check_points(const std::vector<Vec2>& points, std::size_t index, const char* kind) {
  for (const Vec2& p : points) {
    if (!finite(p)) bad_item(index, kind, "a point is not finite");
  }
}

void check_colour(const Color& c, std::size_t index, const char* kind) {
  if (!finite(c)) bad_item(index, kind, "a colour component is not finite");
}

void check_width(double w, std::size_t index, const char* kind) {
  if (!std::isfinite(w) || w < 0.0) bad_item(index, kind, "a width is negative or not finite");
}

// The world points in pixels, into `px`; each within kMaxPixel of the image's origin.
void to_pixels(const std::vector<Vec2>& world, const PixelMap& map, std::size_t index,
               const char* kind, std::vector<Vec2>& px) {
  px.resize(world.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    px[i] = map.to_pixel(world[i]);
    if (!(px[i].cwiseAbs().maxCoeff() <= kMaxPixel)) {
      bad_item(index, kind, "a point lies more than 1e7 px outside the image");
    }
  }
}

// The fill, then the outline as a closed stroke centred on the edge.
void add_polygon(const FilledPolygon& poly, std::size_t index, const PixelMap& map, Tessellator& t,
                 std::vector<Vec2>& scratch) {
  check_points(poly.points, index, "FilledPolygon");
  check_colour(poly.fill, index, "FilledPolygon");
  check_colour(poly.outline, index, "FilledPolygon");
  check_width(poly.outline_width, index, "FilledPolygon");
  to_pixels(poly.points, map, index, "FilledPolygon", scratch);
  if (scratch.size() >= 3 && t.begin(poly.fill, false)) t.polygon(scratch);
  t.end();
  if (poly.outline_width > 0.0 && t.begin(poly.outline, true)) {
    t.stroke(scratch, poly.outline_width, true);
  }
  t.end();
}

void add_polyline(const Polyline& line, std::size_t index, const PixelMap& map, Tessellator& t,
                  std::vector<Vec2>& scratch) {
  check_points(line.points, index, "Polyline");
  check_colour(line.color, index, "Polyline");
  check_width(line.width, index, "Polyline");
  to_pixels(line.points, map, index, "Polyline", scratch);
  if (line.width > 0.0 && t.begin(line.color, true)) {
    t.stroke(scratch, line.width, line.closed);
  }
  t.end();
}

// A polygon of disk_segments(r) sides with the disk's exact area, then its outline.
void add_disk(const Disk& disk, std::size_t index, const PixelMap& map, Tessellator& t,
              std::vector<Vec2>& scratch) {
  if (!finite(disk.centre)) bad_item(index, "Disk", "the centre is not finite");
  if (!std::isfinite(disk.radius) || disk.radius < 0.0) {
    bad_item(index, "Disk", "the radius is negative or not finite");
  }
  check_colour(disk.fill, index, "Disk");
  check_colour(disk.outline, index, "Disk");
  check_width(disk.outline_width, index, "Disk");
  const double r_px = disk.radius * map.scale;
  const Vec2 c = map.to_pixel(disk.centre);
  if (!(r_px + c.cwiseAbs().maxCoeff() <= kMaxPixel)) {
    bad_item(index, "Disk", "it reaches more than 1e7 px outside the image");
  }
  if (!(r_px > 0.0)) return;
  Tessellator::circle(c, r_px, disk_segments(r_px), scratch);
  if (t.begin(disk.fill, false)) t.polygon(scratch);
  t.end();
  if (disk.outline_width > 0.0 && t.begin(disk.outline, true)) {
    t.stroke(scratch, disk.outline_width, true);
  }
  t.end();
}

}  // namespace

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

bool finite(const Color& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

void batch_scene(const Scene& scene, const PixelMap& map, int width, int height,
                 SceneBatch& batch) {
  batch.vertices.clear();
  batch.runs.clear();
  batch.labels.clear();
  batch.mask.reset(width, height);
  Tessellator t(batch.vertices, batch.runs, batch.mask, batch.layer);
  for (std::size_t index = 0; index < scene.items.size(); ++index) {
    const Item& item = scene.items[index];
    if (const auto* poly = std::get_if<FilledPolygon>(&item)) {
      add_polygon(*poly, index, map, t, batch.scratch);
    } else if (const auto* line = std::get_if<Polyline>(&item)) {
      add_polyline(*line, index, map, t, batch.scratch);
    } else if (const auto* disk = std::get_if<Disk>(&item)) {
      add_disk(*disk, index, map, t, batch.scratch);
    } else if (const auto* label = std::get_if<Label>(&item)) {
      check_colour(label->color, index, "Label");
      batch.labels.push_back(label);
    }
  }
  batch.mask.rects(batch.rects);
}

}  // namespace fingergait::render::internal
