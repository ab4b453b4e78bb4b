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

}  // namespace fingergait::cli
