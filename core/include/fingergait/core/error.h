// Errors that cross module boundaries, in four tiers (the first three Drake's DRAKE_ASSERT,
// DRAKE_DEMAND and DRAKE_THROW_UNLESS):
//
// - FINGERGAIT_ASSERT(condition): a debug-only check for the hot path (the condition is
//   compiled but not evaluated under NDEBUG).
// - FINGERGAIT_DEMAND(condition): an always-on check of an internal invariant. A broken one
//   is a bug, not a failure of the input or of the run: it throws InternalError naming the
//   file, the line and the condition, which nothing in the library catches; the command line
//   reports it as "internal error: FILE:LINE: ..." with exit code 1 (an exception rather than
//   std::abort, so that staged output directories are still cleaned up on the way out).
// - Exceptions for everything else, each caught where it is documented: InputError for bad
//   user input (a malformed shape, a non-finite number, a curve that is not convex, ...),
//   thrown at the entry point that received it and caught once, in the command-line program,
//   which prints what() on one line and exits with 2; std::invalid_argument for a public
//   function's documented argument checks; and the run's own failures (sim/failure.h:
//   RunError, exit 3).
// - EnvironmentError for the machine the program runs on rather than its input or its code:
//   no OpenGL context (neither OSMesa nor EGL opens, makes a context or makes it current, a
//   GL function missing from the library loaded at run time), an output file that cannot
//   be written for the medium's sake (disk full, a file size limit, an I/O error, no file
//   descriptors or memory left: io.h's is_environment_errno). A directory the user named
//   that cannot be written (missing, not a directory, no permission, read-only) stays
//   InputError. The command line prints "environment: " and what() on one line and exits
//   with 5.
#pragma once

#include <stdexcept>
#include <string>

namespace fingergait {

// what() is one line: the message's control characters (a newline, a NUL of a YAML string
// "\u0000", …) escaped as \xHH (io.h: escape_control), so that a value quoted from the input
// can neither break the line nor cut it short.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what);
};

// The environment failed the program (see above): what() names what and why, e.g.
// "GlContext: no backend: OSMesa: ...; EGL: ..." or "cannot write 'DIR/trajectory.csv': No
// space left on device".
class EnvironmentError : public std::runtime_error {
 public:
  explicit EnvironmentError(const std::string& what) : std::runtime_error(what) {}
};

// A broken internal invariant (FINGERGAIT_DEMAND): "FILE:LINE: invariant failed: CONDITION".
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& what) : std::logic_error(what) {}
};

namespace internal {
// Throws InternalError "FILE:LINE: invariant failed: CONDITION".
[[noreturn]] void demand_failed(const char* condition, const char* file, int line);
}  // namespace internal

}  // namespace fingergait

#define FINGERGAIT_DEMAND(condition)                                                         \
  do {                                                                                       \
    if (!(condition)) ::fingergait::internal::demand_failed(#condition, __FILE__, __LINE__); \
  } while (false)

// A point the code cannot reach when its invariants hold: FINGERGAIT_DEMAND(false), with `what`
// (a string literal) in place of the condition.
#define FINGERGAIT_UNREACHABLE(what) ::fingergait::internal::demand_failed(what, __FILE__, __LINE__)

#ifdef NDEBUG
#define FINGERGAIT_ASSERT(condition)                         \
  do {                                                       \
    static_cast<void>(sizeof(static_cast<bool>(condition))); \
  } while (false)
#else
#define FINGERGAIT_ASSERT(condition) FINGERGAIT_DEMAND(condition)
#endif
