// The qhull convex-hull force-closure test (see qhull_force_closure.h).
#include "support/qhull_force_closure.h"

#include <libqhull_r/qhull_ra.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace fingergait::test_support {
namespace {

// Where qhull's error and warning messages go: /dev/null, opened once and kept open.
FILE* qhull_message_sink() {
  static FILE* const sink = std::fopen("/dev/null", "w");
  if (sink == nullptr) throw std::runtime_error("qhull_force_closure: cannot open /dev/null");
  return sink;
}

// Owns one qhull run: qh_zero on construction, qh_freeqhull + qh_memfreeshort on
// destruction, so every exit path releases qhull's long and short memory.
class QhullRun {
 public:
  explicit QhullRun(FILE* err) { qh_zero(&qh_, err); }
  ~QhullRun() {
    int curlong = 0;
    int totlong = 0;
    qh_freeqhull(&qh_, !qh_ALL);
    qh_memfreeshort(&qh_, &curlong, &totlong);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;
  qhT* get() { return &qh_; }

 private:
  qhT qh_;
};

}  // namespace

bool qhull_force_closure(std::span<const Wrench> w) {
  // Pack the points into a reused per-thread coordinate buffer.
  thread_local std::vector<coordT> coords;
  coords.resize(3 * w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!w[i].allFinite()) throw std::invalid_argument("qhull_force_closure: non-finite wrench");
    for (int k = 0; k < 3; ++k) coords[3 * i + static_cast<std::size_t>(k)] = w[i](k);
  }
  if (w.size() < 4) return false;

  // A coordinate that is the same for every point puts them all in one plane: flat, not
  // FC. qhull reports this (and identical points) as input or internal errors, so it is
  // decided here and every qhull error left but the singular one is a real failure.
  for (int k = 0; k < 3; ++k) {
    bool constant = true;
    for (std::size_t i = 1; i < w.size() && constant; ++i) constant = w[i](k) == w[0](k);
    if (constant) return false;
  }

  // Build the hull; a flat input is qhull's singular-input error and means not FC.
  FILE* const sink = qhull_message_sink();
  QhullRun run(sink);
  qhT* const qh = run.get();
  char options[] = "qhull Qt";
  const int rc =
      qh_new_qhull(qh, 3, static_cast<int>(w.size()), coords.data(), False, options, nullptr, sink);
  if (rc == qh_ERRsingular) return false;
  if (rc != qh_ERRnone) {
    throw std::runtime_error("qhull_force_closure: qhull failed with code " + std::to_string(rc));
  }

  // The origin must lie below every facet's hyperplane by the margin δ.
  const double margin = 4.0 * qh->DISTround + (qh->max_outside > 0.0 ? qh->max_outside : 0.0);
  for (facetT* facet = qh->facet_list; facet != nullptr && facet->next != nullptr;
       facet = facet->next) {
    if (!(facet->offset < -margin)) return false;
  }
  return true;
}

}  // namespace fingergait::test_support
