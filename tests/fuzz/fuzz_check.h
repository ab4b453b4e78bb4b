// The checks the fuzz targets share: a finding prints what broke and traps.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace fingergait::fuzz {

// Prints `what` and `detail` on standard error and stops the process, which libFuzzer
// records as a crash with the input that caused it.
[[noreturn]] inline void fail(std::string_view what, std::string_view detail = {}) {
  std::fprintf(stderr, "fuzz finding: %.*s\n%.*s\n", static_cast<int>(what.size()), what.data(),
               static_cast<int>(detail.size()), detail.data());
  __builtin_trap();
}

// An InputError's message: one line, starting with `prefix`.
inline void check_one_line(std::string_view message, std::string_view prefix) {
  if (message.find('\n') != std::string_view::npos)
    fail("a message on more than one line", message);
  if (message.substr(0, prefix.size()) != prefix) {
    fail("a message that does not start with '" + std::string(prefix) + "'", message);
  }
}

}  // namespace fingergait::fuzz
