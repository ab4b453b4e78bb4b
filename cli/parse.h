// Strict parsing of command-line values: every malformed value is an InputError that
// names the flag and the value.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fingergait::cli {

// A finite double with nothing after it.
double parse_double(std::string_view text, std::string_view what);
// "U1,U2,…": finite doubles separated by commas.
std::vector<double> parse_double_list(std::string_view text, std::string_view what);

// Numbers beyond this in magnitude are typos, not inputs (scenarios bound theirs alike).
inline constexpr double kMaxMagnitude = 1e6;
// A finite double of magnitude at most kMaxMagnitude.
double parse_bounded_double(std::string_view text, std::string_view what);
// The friction coefficient of --mu: a number in (0, kMaxMagnitude].
double parse_mu(std::string_view text);

}  // namespace fingergait::cli
