// The public part of atlas_figure.h that is no one figure's: the cell geometry and colours,
// the 3-D view's projection, and atlas_figure(), which checks the atlas and draws Fig. 2, 4
// or 6 (fig2_two_fingers.cpp, fig4_slice.cpp, fig6_volume.cpp).
#include "fingergait/figures/atlas_figure.h"

#include <bit>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "figure_common.h"

namespace fingergait::figures {

using render::Color;

Vec2 cell_centre_world(int i1, int i2, int n) {
  return Vec2(atlas_cell_u(i1, n), atlas_cell_u(i2, n));
}

Color atlas_cell_color(int fingers, std::uint8_t value) {
  if (value == 0) return {0, 0, 0, 0};
  if (fingers == 2) return kFcShade;
  if (std::popcount(static_cast<unsigned>(value & 7)) >= 2) return kRegionGait;
  switch (value) {
    case kPair12:
      return kRegionF12;
    case kPair13:
      return kRegionF13;
    case kPair23:
      return kRegionF23;
    case kTriple:
      return kRegionF123;
    default:
      return {0, 0, 0, 0};
  }
}

Vec2 c3_project(const Vec3& u) { return internal::c3_camera().project(u); }

AtlasFigure atlas_figure(const Curve& curve, double mu, const AtlasRequest& request,
                         const Atlas& atlas, const AtlasFigureOptions& options) {
  if (options.width < 320 || options.height < 240)
    throw std::invalid_argument("atlas_figure: image " + std::to_string(options.width) + "x" +
                                std::to_string(options.height) + " is smaller than 320x240");
  const std::size_t n = static_cast<std::size_t>(request.res);
  const bool volume = request.fingers == 3 && !request.slice_u3;
  const std::size_t dims = volume ? 3 : 2;
  std::size_t cells = 1;
  for (std::size_t d = 0; d < dims; ++d) cells *= n;
  if ((request.fingers != 2 && request.fingers != 3) || request.res < 1 ||
      atlas.shape != std::vector<std::size_t>(dims, n) || atlas.cells.size() != cells)
    throw std::invalid_argument("atlas_figure: the atlas's shape does not fit the request");

  AtlasFigure fig;
  fig.width = options.width;
  fig.height = options.height;
  fig.scene.background = kAtlasBackground;
  if (request.fingers == 2) {
    internal::two_finger_figure(fig, curve, mu, atlas, options);
  } else if (request.slice_u3) {
    internal::slice_figure(fig, curve, mu, *request.slice_u3, atlas, options);
  } else {
    internal::volume_figure(fig, curve, mu, atlas, options);
  }
  return fig;
}

}  // namespace fingergait::figures
