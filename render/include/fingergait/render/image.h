// An RGBA8 image in memory, the currency between the GL context and the PNG writer.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fingergait::render {

// Row-major, TOP row first, 4 bytes per pixel in the order R, G, B, A (straight alpha).
// pixels.size() == 4 * width * height.
struct ImageRgba8 {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  // The pixel in column x (from the left) and row y (from the top).
  std::array<std::uint8_t, 4> at(int x, int y) const {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                               static_cast<std::size_t>(x));
    return {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
  }
};

}  // namespace fingergait::render
