// The wrench-file reader (wrench_io.h).
#include "fingergait/core/wrench_io.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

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
  // Control bytes other than tab, newline and carriage return anywhere mean this is not a
  // text file (checked first, so that binary data is named as such wherever it starts).
  int control_line = 1;
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '\n') {
      ++control_line;
    } else if ((byte < 0x20 && ch != '\t' && ch != '\r') || byte == 0x7f) {
      constexpr std::string_view kHex = "0123456789abcdef";
      throw InputError(source_name + " line " + std::to_string(control_line) +
                       ": not a text file (control byte 0x" + kHex[byte >> 4] +
                       kHex[byte & 0xf] + ")");
    }
  }

  std::vector<Wrench> wrenches;
  int number = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    const std::string where = source_name + " line " + std::to_string(number);

    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }

    // Fields separated by spaces, tabs and carriage returns.
    std::vector<std::string_view> tokens;
    for (std::size_t pos = 0; pos < line.size();) {
      const std::size_t start = line.find_first_not_of(" \t\r", pos);
      if (start == std::string_view::npos) break;
      std::size_t stop = line.find_first_of(" \t\r", start);
      if (stop == std::string_view::npos) stop = line.size();
      tokens.push_back(line.substr(start, stop - start));
      pos = stop;
    }
    if (tokens.empty()) continue;
    if (tokens.size() != 3) {
      throw InputError(where + ": expected three numbers 'fx fy tau', got " +
                       std::to_string(tokens.size()) +
                       (tokens.size() == 1 ? " field" : " fields"));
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
  }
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
