// SIGINT and SIGTERM for the commands that write outputs: while a StopSignals lives, the
// first such signal only sets a flag (async-signal-safe); the command sees it at its next
// step, finishes or abandons its staged outputs (output_dir.h) and exits with 130. The
// handlers are one-shot (SA_RESETHAND): a second signal ends the program at once.
#pragma once

#include <memory>
#include <optional>
#include <string>

namespace fingergait::cli {

inline constexpr int kInterruptedExitCode = 130;

class StopSignals {
 public:
  StopSignals();   // installs the handlers (std::runtime_error when sigaction fails)
  ~StopSignals();  // restores the previous ones
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct Saved;
  std::unique_ptr<Saved> saved_;
};

// "interrupted by SIGINT" (or SIGTERM) once a signal has arrived; empty before.
std::optional<std::string> stop_requested();

// For render and atlas, which stage everything: when a signal arrived during the work,
// prints "fingergait: CAUSE; DIR is left as it was" and returns true (the caller returns
// kInterruptedExitCode without committing).
bool abandoned_on_signal(const std::string& dir);

}  // namespace fingergait::cli
