// The command line's one error boundary: what a command throws becomes one line on standard
// error and an exit code.
#pragma once

#include <functional>
#include <string>

namespace fingergait::cli {

// Prints "fingergait: MESSAGE" as one line: a newline or other control character that the
// message quotes from the input is written as \xNN (core/io.h: escape_control).
void print_error(const std::string& message);

// Runs `body` and returns its exit code. InputError (bad input): its message and 2.
// EnvironmentError (no GL context, an output the medium cannot take: core/error.h):
// "environment: WHAT" and 5. Any other exception — a broken invariant (core/error.h:
// InternalError, "FILE:LINE: invariant failed: ...") or another bug — "internal error: WHAT"
// and 1. A run's own failures never get here: the commands report them themselves (exit 3).
int report_errors(const std::function<int()>& body);

}  // namespace fingergait::cli
