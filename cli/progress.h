// A progress bar on standard error: drawn only when standard error is a terminal and the
// work has already taken longer than a second.
#pragma once

#include <chrono>
#include <string>

namespace fingergait::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void update(double fraction);

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  bool drawn_ = false;
};

}  // namespace fingergait::cli
