// Reading the whitespace-separated number tables of points and wrench files (private to
// core/). Both formats: '#' starts a comment, blank lines are skipped, fields are separated
// by spaces, tabs and carriage returns, and control bytes anywhere mean the input is not a
// text file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fingergait/core/error.h"

namespace fingergait::internal {

// Throws InputError "NAME line L: not a text file (control byte 0xHH)" for the first
// control byte other than tab, newline and carriage return (checked before anything else,
// so that binary data is named as such wherever it starts).
inline void require_text(std::string_view text, const std::string& name) {
  int line = 1;
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '\n') {
      ++line;
    } else if ((byte < 0x20 && ch != '\t' && ch != '\r') || byte == 0x7f) {
      constexpr std::string_view kHex = "0123456789abcdef";
      std::string hex;
      hex += kHex[byte >> 4];
      hex += kHex[byte & 0xf];
      throw InputError(name + " line " + std::to_string(line) +
                       ": not a text file (control byte 0x" + hex + ")");
    }
  }
}

// Calls row(line_number, fields) for every line that holds fields after its comment is
// removed; line numbers count from 1.
template <class Row>
void for_each_row(std::string_view text, Row&& row) {
  int line_number = 0;
  std::vector<std::string_view> fields;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    ++line_number;
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    fields.clear();
    for (std::size_t pos = 0; pos < line.size();) {
      const std::size_t start = line.find_first_not_of(" \t\r", pos);
      if (start == std::string_view::npos) break;
      std::size_t stop = line.find_first_of(" \t\r", start);
      if (stop == std::string_view::npos) stop = line.size();
      fields.push_back(line.substr(start, stop - start));
      pos = stop;
    }
    if (!fields.empty()) row(line_number, fields);
  }
}

}  // namespace fingergait::internal
