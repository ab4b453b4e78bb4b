#include "fingergait/core/error.h"

#include <cstdio>

namespace fingergait {

std::string one_line(std::string_view message) {
  std::string line;
  for (const char ch : message) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      line += "\\n";
    } else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      line += hex;
    } else {
      line += ch;
    }
  }
  return line;
}

}  // namespace fingergait
