#include "parse.h"

#include <charconv>
#include <cmath>

#include "fingergait/core/error.h"

namespace fingergait::cli {

double parse_double(std::string_view text, std::string_view what) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value))
    throw InputError(std::string(what) + ": expected a finite number, got '" + std::string(text) +
                     "'");
  return value;
}

std::vector<double> parse_double_list(std::string_view text, std::string_view what) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    values.push_back(parse_bounded_double(text.substr(start, comma - start), what));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return values;
}

double parse_bounded_double(std::string_view text, std::string_view what) {
  const double value = parse_double(text, what);
  if (std::fabs(value) > kMaxMagnitude)
    throw InputError(std::string(what) + ": magnitude above 1e6 is absurd, got '" +
                     std::string(text) + "'");
  return value;
}

double parse_mu(std::string_view text) {
  const double mu = parse_bounded_double(text, "--mu");
  if (!(mu > 0.0)) throw InputError("--mu: must be positive, got '" + std::string(text) + "'");
  return mu;
}

}  // namespace fingergait::cli
