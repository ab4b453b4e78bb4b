// Ctrl-C during a long call. The call runs with the GIL released; the library's stop hooks
// (sim::RunControl::stop before every step, plan::PlanControl::stop between and within simulations,
// the atlas's progress callback) call SignalPoll::poll, which at most every 20 ms
// re-acquires the GIL and runs PyErr_CheckSignals: Python's own SIGINT handler then raises
// KeyboardInterrupt (or whatever handler the program installed raises), which the poll
// keeps and the call re-raises once it holds the GIL again (rethrow_if_interrupted). So
// Ctrl-C stops a run within a step, as SIGINT stops the CLI.
#pragma once

#include <pybind11/pybind11.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>

namespace fingergait::python {

class SignalPoll {
 public:
  // Called without the GIL (from the thread that released it). True once a handler raised.
  bool poll();
  // The cause a stop hook returns: "interrupted by SIGINT" once poll() is true.
  std::optional<std::string> stop();
  bool interrupted() const { return error_ != nullptr; }
  // With the GIL held: raises the kept exception, if any.
  void rethrow_if_interrupted();

 private:
  std::chrono::steady_clock::time_point last_{};
  std::unique_ptr<pybind11::error_already_set> error_;
};

}  // namespace fingergait::python
