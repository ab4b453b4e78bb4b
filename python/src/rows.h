// The rows of a batch query: an (N, n) array of contact parameters, one grasp a row, checked
// as fg.fc checks its contacts (core/grasp_modes.h: check_contacts) and computed on threads
// with the GIL released.
//
// Contract of for_each_row: body(chunk, row, u) is called once for every row whose contacts
// pass check_contacts, u the row's n parameters. The rows are cut into chunk_count() chunks of
// consecutive rows (the cut depends on N only); one thread visits a chunk's rows in order, so
// a body may append to per-chunk storage without locking. Chunks are taken in increasing
// order by `threads` threads (the calling thread among them). If a row fails the
// check, no chunk is started after the one that found it, and once the running chunks are
// done the lowest such row is reported as check_contacts reports it, named by its row:
// "contacts: row 7: contact 2 must be finite and at most 1e6 in magnitude, got nan" (rows
// from 0 as numpy indexes them, contacts from 1 as fg.fc numbers them). Ctrl-C (polled by
// the calling thread between its chunks, interrupt.h) stops the others after their current
// chunk and raises KeyboardInterrupt. body must not throw; a C++ exception it throws anyway
// (std::bad_alloc) is re-thrown on the calling thread after the others stop.
#pragma once

#include <pybind11/numpy.h>

#include <cstddef>
#include <functional>
#include <span>

namespace fingergait::python {

using ContactArray =
    pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

// The worker threads a `threads` argument asks for: itself if > 0, every hardware thread if
// 0; InputError "threads: must be 0 (all) or more, got -1" if negative.
int resolved_threads(int threads);

class ContactRows {
 public:
  // Checks the shape: 2-D, 2 … 64 columns (InputError "contacts: …" otherwise). The array
  // is kept referenced, so its buffer outlives the query.
  explicit ContactRows(ContactArray a);

  std::size_t rows() const { return rows_; }
  std::size_t contacts() const { return n_; }
  std::size_t chunk_count() const { return (rows_ + chunk_ - 1) / chunk_; }

  // Must be called with the GIL held; releases it while the rows are computed.
  using Body = std::function<void(std::size_t chunk, std::size_t row, std::span<const double> u)>;
  void for_each_row(int threads, const Body& body) const;

 private:
  ContactArray array_;
  std::size_t rows_ = 0;
  std::size_t n_ = 0;
  std::size_t chunk_ = 1;  // rows a chunk
};

}  // namespace fingergait::python
