// libFuzzer target: the points-file reader (parse_point_spline, curve.h) on arbitrary text.
// Every input is read or refused with one InputError line naming the file; a curve that
// is read must be usable: finite points, derivatives and curvature, a positive finite
// perimeter and ρ, and arc length and its inverse that agree.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using fingergait::fuzz::fail;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::shared_ptr<const fingergait::Curve> curve;
  try {
    curve = fingergait::parse_point_spline(text, "fuzz.txt");
  } catch (const fingergait::InputError& e) {
    fingergait::fuzz::check_one_line(e.what(), "points file 'fuzz.txt'");
    return 0;
  }
  const double perimeter = curve->perimeter();
  const double rho = curve->max_radius();
  if (!(std::isfinite(perimeter) && perimeter > 0.0)) fail("perimeter not positive and finite");
  if (!(std::isfinite(rho) && rho > 0.0)) fail("max_radius not positive and finite");
  for (int k = 0; k < 4; ++k) {
    const double u = fingergait::kTwoPi * k / 4.0 + 0.1;
    if (!curve->point(u).allFinite() || !curve->inward_normal(u).allFinite() ||
        !std::isfinite(curve->curvature(u)) || !(curve->curvature(u) > 0.0)) {
      fail("a non-finite point, normal or curvature, or one that is not positive");
    }
    // Half the perimeter forward and back again.
    const double v = curve->parameter_at_arc_length(u, 0.5 * perimeter);
    const double back = curve->arc_length(u, v);
    if (!(std::abs(back - 0.5 * perimeter) <= 1e-6 * perimeter)) {
      fail("arc length and its inverse disagree",
           std::to_string(back) + " vs " + std::to_string(0.5 * perimeter));
    }
  }
  return 0;
}
