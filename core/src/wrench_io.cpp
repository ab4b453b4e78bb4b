// The wrench-file reader (wrench_io.h).
#include "fingergait/core/wrench_io.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "text_table.h"

namespace fingergait {
namespace {

// Larger inputs are not wrench lists; refusing them bounds the work of a bad input.
constexpr std::size_t kMaxBytes = std::size_t{16} << 20;

// A token quoted in a message: control bytes cannot occur (they are refused first), long
// tokens are shortened.
std::string shown(std::string_view token) {
  constexpr std::size_t kShown = 40;
  if (token.size() <= kShown) return "'" + std::string(token) + "'";
  return "'" + std::string(token.substr(0, kShown)) + "...'";
}

}  // namespace

std::vector<Wrench> parse_wrenches(std::string_view text, const std::string& source_name) {
  if (text.size() > kMaxBytes) {
    throw InputError(source_name + ": larger than " + std::to_string(kMaxBytes >> 20) +
                     " MiB; not a wrench file");
  }
  internal::require_text(text, source_name);

  std::vector<Wrench> wrenches;
  internal::for_each_row(text, [&](int number, const std::vector<std::string_view>& tokens) {
    const std::string where = source_name + " line " + std::to_string(number);
    if (tokens.size() != 3) {
      throw InputError(where + ": expected three numbers 'fx fy tau', got " +
                       std::to_string(tokens.size()) + (tokens.size() == 1 ? " field" : " fields"));
    }
    Wrench w;
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = tokens[static_cast<std::size_t>(k)];
      const char* last = token.data() + token.size();
      double value = 0.0;
      const auto result = std::from_chars(token.data(), last, value);
      if (result.ptr != last ||
          (result.ec != std::errc() && result.ec != std::errc::result_out_of_range)) {
        throw InputError(where + ": " + shown(token) + " is not a number");
      }
      if (result.ec == std::errc::result_out_of_range) {
        throw InputError(where + ": " + shown(token) + " is beyond the range of a double");
      }
      if (!std::isfinite(value)) throw InputError(where + ": " + shown(token) + " is not finite");
      w[k] = value;
    }
    wrenches.push_back(w);
  });
  if (wrenches.empty()) {
    throw InputError(source_name + ": no wrenches (the " +
                     (text.empty() ? std::string("input is empty") : "input holds only comments") +
                     ")");
  }
  return wrenches;
}

std::vector<Wrench> read_wrenches(const std::string& path) {
  const std::string name = "wrench file '" + path + "'";
  std::string text;
  switch (read_bounded(path, kMaxBytes, text)) {
    case ReadStatus::ok:
      break;
    case ReadStatus::is_directory:
      throw InputError(name + ": is a directory");
    case ReadStatus::cannot_open:
      throw InputError(name + ": cannot be read");
    case ReadStatus::read_error:
      throw InputError(name + ": read error");
  }
  return parse_wrenches(text, name);
}

}  // namespace fingergait
