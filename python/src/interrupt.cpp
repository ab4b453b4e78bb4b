#include "interrupt.h"

namespace fingergait::python {

namespace py = pybind11;

bool SignalPoll::poll() {
  if (error_) return true;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(20)) return false;
  last_ = now;
  const py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) error_ = std::make_unique<py::error_already_set>();
  return error_ != nullptr;
}

std::optional<std::string> SignalPoll::stop() {
  if (poll()) return std::string("interrupted by SIGINT");
  return std::nullopt;
}

void SignalPoll::rethrow_if_interrupted() {
  if (!error_) return;
  const std::unique_ptr<py::error_already_set> error = std::move(error_);
  throw py::error_already_set(*error);
}

}  // namespace fingergait::python
