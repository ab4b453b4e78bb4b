// Errors that cross module boundaries.
//
// InputError is bad user input (a malformed shape, a non-finite number, a curve that is
// not convex, ...). It is thrown at the entry point that received the input and caught
// once, in the command-line program, which prints what() on one line and exits with 2.
// Internal invariants are asserts; they never throw.
#pragma once

#include <stdexcept>
#include <string>

namespace fingergait {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace fingergait
