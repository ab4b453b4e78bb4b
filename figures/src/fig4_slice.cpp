// Fig. 4: a slice of C_3 at fixed u3, its region types and gait transition regions
// (atlas_figure.h).
#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "figure_common.h"

namespace fingergait::figures::internal {

using render::Scene;

void slice_figure(AtlasFigure& fig, const Curve& curve, double mu, double u3, const Atlas& atlas,
                  const AtlasFigureOptions& opt) {
  Scene& scene = fig.scene;
  const SquareLayout l = square_layout(opt.width, opt.height);
  Page page(scene, opt.width, opt.height);
  square_cells(fig, page, l, 3, atlas);

  square_axes(page, scene, l, "u" + sub(1), "u" + sub(2));
  title(page, l, opt.width,
        "C" + sub(3) + " at u" + sub(3) + " = " + fmt(u3) + " — " + object_text(curve, mu));

  // Legend: the region types, then what white means.
  const Legend legend(page, l);
  const std::array<std::pair<std::uint8_t, std::string>, 5> entries{
      {{kPair12, "F" + sub(1) + sub(2) + ": fingers 1, 2 (FC-2)"},
       {kPair13, "F" + sub(1) + sub(3) + ": fingers 1, 3 (FC-2)"},
       {kPair23, "F" + sub(2) + sub(3) + ": fingers 2, 3 (FC-2)"},
       {kTriple, "F" + sub(1) + sub(2) + sub(3) + ": FC-3, no pair"},
       {kPair12 | kPair13, "two FC-2 sets (gait transition)"}}};
  double y = legend.top;
  for (const auto& [value, text] : entries) {
    legend.swatch(y, atlas_cell_color(3, value), text);
    y += legend.row;
  }
  y += 0.6 * legend.row;
  legend.note(y, "white: not force-closure, or");
  legend.note(y + 0.9 * legend.row, "two contacts coincide");
}

}  // namespace fingergait::figures::internal
