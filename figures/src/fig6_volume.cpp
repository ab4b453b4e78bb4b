// Fig. 6: the FC-2 contact regions of C_3 in the 3-D view of the cube (atlas_figure.h).
#include <cstddef>
#include <string>

#include "figure_common.h"

namespace fingergait::figures::internal {

void volume_figure(AtlasFigure& fig, const Curve& curve, double mu, const Atlas& atlas,
                   const AtlasFigureOptions& opt) {
  const SquareLayout l = square_layout(opt.width, opt.height);
  Page page(fig.scene, opt.width, opt.height);
  volume_body(fig, page, l, atlas, opt, 0.0f);
  const std::size_t n = atlas.shape[0];
  const int k = fig.subsample;
  title(page, l, opt.width, "FC-2 contact regions in C" + sub(3) + " — " + object_text(curve, mu));

  // Legend: the region types, then how the cells were sampled.
  const Legend legend(page, l);
  double y = legend.top;
  for (const auto& [value, text] : fc2_region_entries()) {
    legend.swatch(y, atlas_cell_color(3, value), text);
    y += legend.row;
  }
  y += 0.6 * legend.row;
  legend.note(
      y, k == 1 ? "every cell drawn" : "one cell in " + std::to_string(k) + " along each axis");
  legend.note(y + 0.9 * legend.row, "N = " + std::to_string(n) + ", FC-3 cells not shown");
}

}  // namespace fingergait::figures::internal
