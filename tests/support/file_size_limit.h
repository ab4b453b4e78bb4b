// A medium that is full, for the tests of the environment tier (core/error.h:
// EnvironmentError): while a FileSizeLimit lives, this process (and any child it starts, which
// inherits both) may not grow a file past `bytes` (RLIMIT_FSIZE, what `ulimit -f` sets), and a
// write past it fails with EFBIG instead of raising SIGXFSZ. The destructor restores both.
#pragma once

#include <sys/resource.h>

#include <csignal>

namespace fingergait::test_support {

class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*previous_)(int) = SIG_DFL;
};

}  // namespace fingergait::test_support
