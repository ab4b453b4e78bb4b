// Errors that cross module boundaries.
//
// InputError is bad user input (a malformed shape, a non-finite number, a curve that is
// not convex, ...). It is thrown at the entry point that received the input and caught
// once, in the command-line program, which prints what() on one line and exits with 2.
// Internal invariants are asserts; they never throw.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace fingergait {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// A message made one line, as the CLI prints it and the Python package's InputError carries
// it: a newline that the message quotes from the input becomes \n, any other control
// character (below 0x20, and 0x7f) \xHH.
std::string one_line(std::string_view message);

}  // namespace fingergait
