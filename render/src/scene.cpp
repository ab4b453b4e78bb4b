#include "fingergait/render/scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fingergait::render {

PixelMap pixel_map(const View& view, int width, int height) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("pixel_map: image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is empty");
  }
  if (!std::isfinite(view.x_min) || !std::isfinite(view.x_max) || !std::isfinite(view.y_min) ||
      !std::isfinite(view.y_max)) {
    throw std::invalid_argument("pixel_map: view bounds are not finite");
  }
  if (!(view.x_max > view.x_min) || !(view.y_max > view.y_min)) {
    throw std::invalid_argument("pixel_map: empty view (need x_min < x_max and y_min < y_max)");
  }

  // The limiting direction fixes the scale; the other one is widened about the centre.
  PixelMap map;
  map.scale = std::min(width / (view.x_max - view.x_min), height / (view.y_max - view.y_min));
  if (!std::isfinite(map.scale) || !(map.scale > 0.0)) {
    throw std::invalid_argument("pixel_map: view too small or too large for a finite scale");
  }
  const double cx = 0.5 * (view.x_min + view.x_max);
  const double cy = 0.5 * (view.y_min + view.y_max);
  map.x0 = 0.5 * width - map.scale * cx;
  map.y0 = 0.5 * height + map.scale * cy;
  return map;
}

}  // namespace fingergait::render
