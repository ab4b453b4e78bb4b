// Checks of the numbers Python hands in, with the one-line InputError messages of the
// CLI's flags (cli/parse.h), named by the keyword argument instead of the flag.
#pragma once

#include <cmath>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

namespace fingergait::python {

// A finite number of magnitude at most 1e6 (cli/parse.h: parse_bounded_double).
inline double checked_number(double x, const std::string& what) {
  if (!std::isfinite(x))
    throw InputError(what + ": expected a finite number, got " + format_double(x));
  if (std::fabs(x) > 1e6)
    throw InputError(what + ": magnitude above 1e6 is absurd, got " + format_double(x));
  return x;
}

// The friction coefficient: a number in (0, 1e6] (cli/parse.h: parse_mu).
inline double checked_mu(double mu) {
  checked_number(mu, "mu");
  if (!(mu > 0.0)) throw InputError("mu: must be positive, got " + format_double(mu));
  return mu;
}

}  // namespace fingergait::python
