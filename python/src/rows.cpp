#include "rows.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/types.h"
#include "interrupt.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

// Chunks of at most this many rows (about 0.5 ms of fc_batch at n = 3), at least 64 of them
// where there are rows enough, so that two threads balance and Ctrl-C is seen soon.
constexpr std::size_t kMaxChunk = 1024;
constexpr std::size_t kMinChunks = 64;

// Whether check_contacts accepts u: the same conditions, without building its messages.
// Two contacts coincide when |remainder(u_i − u_j, 2π)| < 1e-9. std::remainder is exact but
// slow, so it is asked only where d − 2π·round(d / 2π), within 1e-9 of it for |d| ≤ 2e6
// (the rounding of d / 2π and of the product, each below 2e6 · 2^−52 ≈ 5e-10), is below 1e-6.
bool contacts_ok(std::span<const double> u) {
  for (const double x : u)
    if (!std::isfinite(x) || std::fabs(x) > 1e6) return false;
  for (std::size_t i = 0; i < u.size(); ++i)
    for (std::size_t j = i + 1; j < u.size(); ++j) {
      const double d = u[i] - u[j];
      if (std::fabs(d - kTwoPi * std::nearbyint(d / kTwoPi)) > 1e-6) continue;
      if (std::fabs(std::remainder(d, kTwoPi)) < 1e-9) return false;
    }
  return true;
}

std::string shape_of(const ContactArray& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

int resolved_threads(int threads) {
  if (threads < 0)
    throw InputError("threads: must be 0 (all) or more, got " + std::to_string(threads));
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

ContactRows::ContactRows(ContactArray a) : array_(std::move(a)) {
  if (array_.ndim() != 2)
    throw InputError(
        "contacts: expected an (N, n) array, one grasp of n contact parameters a row, got shape " +
        shape_of(array_));
  rows_ = static_cast<std::size_t>(array_.shape(0));
  n_ = static_cast<std::size_t>(array_.shape(1));
  if (n_ < 2)
    throw InputError("contacts: need at least two contacts a row, got shape " + shape_of(array_));
  if (n_ > static_cast<std::size_t>(kMaxContacts))
    throw InputError("contacts: at most " + std::to_string(kMaxContacts) +
                     " contacts a row, got shape " + shape_of(array_));
  chunk_ = std::clamp<std::size_t>(rows_ / kMinChunks, 1, kMaxChunk);
}

void ContactRows::for_each_row(int threads, const Body& body) const {
  const std::size_t chunks = chunk_count();
  const int pool_size = static_cast<int>(std::min<std::size_t>(
      static_cast<std::size_t>(resolved_threads(threads)), std::max<std::size_t>(chunks, 1)));
  const double* data = array_.data();
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> first_bad{rows_};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::atomic_flag failed;
  SignalPoll signals;

  auto work = [&](bool polls) {
    try {
      while (!stop.load(std::memory_order_relaxed)) {
        const std::size_t c = next.fetch_add(1, std::memory_order_relaxed);
        if (c >= chunks) return;
        const std::size_t end = std::min(rows_, (c + 1) * chunk_);
        for (std::size_t r = c * chunk_; r < end; ++r) {
          const std::span<const double> u(data + r * n_, n_);
          if (contacts_ok(u)) {
            body(c, r, u);
            continue;
          }
          std::size_t seen = first_bad.load();
          while (r < seen && !first_bad.compare_exchange_weak(seen, r)) {
          }
          stop = true;  // the chunks already taken finish, so the lowest bad row is found
        }
        if (polls && signals.poll()) stop = true;
      }
    } catch (...) {
      if (!failed.test_and_set()) failure = std::current_exception();
      stop = true;
    }
  };
  {
    const py::gil_scoped_release release;
    std::vector<std::jthread> pool;
    for (int t = 1; t < pool_size; ++t) pool.emplace_back(work, false);
    work(true);
  }  // joined, and the GIL held again
  signals.rethrow_if_interrupted();
  if (failure) std::rethrow_exception(failure);
  const std::size_t bad = first_bad.load();
  if (bad < rows_) {
    check_contacts(std::span<const double>(data + bad * n_, n_),
                   "contacts: row " + std::to_string(bad));
    FINGERGAIT_DEMAND(false);  // check_contacts refuses what contacts_ok refuses
  }
}

}  // namespace fingergait::python
