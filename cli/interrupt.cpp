#include "interrupt.h"

#include <signal.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace fingergait::cli {

namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int signo) {
  g_signal = signo;
  g_stop.store(true, std::memory_order_relaxed);
}

}  // namespace

struct StopSignals::Saved {
  struct sigaction old_int {
  }, old_term{};
};

StopSignals::StopSignals() : saved_(std::make_unique<Saved>()) {
  struct sigaction action {};
  action.sa_handler = &on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  if (::sigaction(SIGINT, &action, &saved_->old_int) != 0 ||
      ::sigaction(SIGTERM, &action, &saved_->old_term) != 0) {
    throw std::runtime_error(std::string("sigaction failed: ") + std::strerror(errno));
  }
}

StopSignals::~StopSignals() {
  ::sigaction(SIGINT, &saved_->old_int, nullptr);
  ::sigaction(SIGTERM, &saved_->old_term, nullptr);
}

std::optional<std::string> stop_requested() {
  if (!g_stop.load(std::memory_order_relaxed)) return std::nullopt;
  const int signo = g_signal;
  return std::string("interrupted by ") + (signo == SIGINT    ? "SIGINT"
                                           : signo == SIGTERM ? "SIGTERM"
                                                              : "signal " + std::to_string(signo));
}

bool abandoned_on_signal(const std::string& dir) {
  const std::optional<std::string> cause = stop_requested();
  if (!cause) return false;
  std::fprintf(stderr, "fingergait: %s; %s is left as it was\n", cause->c_str(), dir.c_str());
  return true;
}

}  // namespace fingergait::cli
