// fc_batch: fc (fc.cpp) of every row of an (N, n) array of contacts, on threads with the GIL
// released (rows.h). Each row is computed by the calls fc makes, on the same doubles, so
// every result equals fc's on that row:
//   W = the edge wrenches edge_wrenches(curve, u_i, μ) of the row (grasp_map's columns),
//   force_closure(W); when force-closure, fc_grasp_id(W) and epsilon_l1(W, ρ) (their
//   _of_force_closure forms, which skip the test of W that each would repeat); else no
//   modes and ε = 0 (what epsilon_l1 returns for a set that is not force-closure).
// The modes come back as an (N, k) uint64 array: row r's modes as ContactMasks (bit i set ⇔
// contact i + 1, core/grasp_modes.h), in fc's order, then zeros; k is the most modes of any
// row (0 when no row is force-closure).
#include <pybind11/numpy.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "bindings.h"
#include "checks.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/wrench.h"
#include "rows.h"
#include "shape.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

// The modes of a chunk's rows: counts[r - first] of them a row, one after the other.
struct alignas(64) ChunkModes {  // a cache line each: chunks of two threads side by side
  std::vector<std::uint32_t> counts;
  std::vector<ContactMask> masks;
};

py::tuple fc_batch(const py::object& shape, double mu, const ContactArray& contacts, int threads) {
  const std::shared_ptr<const Curve> curve = curve_arg(shape, "shape");
  checked_mu(mu);
  const ContactRows rows(contacts);
  resolved_threads(threads);
  const std::size_t N = rows.rows();
  py::array_t<bool> closed(static_cast<py::ssize_t>(N));
  py::array_t<double> eps(static_cast<py::ssize_t>(N));
  bool* fc_out = closed.mutable_data();
  double* eps_out = eps.mutable_data();
  std::vector<ChunkModes> modes(rows.chunk_count());
  const double rho = curve->max_radius();

  rows.for_each_row(threads, [&](std::size_t chunk, std::size_t r, std::span<const double> u) {
    Wrench w[2 * kMaxContacts];
    for (std::size_t i = 0; i < u.size(); ++i) {
      const EdgeWrenches e = edge_wrenches(*curve, u[i], mu);
      w[2 * i] = e.plus;
      w[2 * i + 1] = e.minus;
    }
    const std::span<const Wrench> W(w, 2 * u.size());
    const bool fc = force_closure(W);
    fc_out[r] = fc;
    eps_out[r] = 0.0;
    ChunkModes& m = modes[chunk];
    m.counts.push_back(0);
    if (!fc) return;
    eps_out[r] = epsilon_l1_of_force_closure(W, rho);
    const std::vector<ContactMask> found = fc_grasp_id_of_force_closure(W);
    m.counts.back() = static_cast<std::uint32_t>(found.size());
    m.masks.insert(m.masks.end(), found.begin(), found.end());
  });

  std::size_t k = 0;
  for (const ChunkModes& m : modes)
    for (const std::uint32_t c : m.counts) k = std::max<std::size_t>(k, c);
  py::array_t<std::uint64_t> mode_out({static_cast<py::ssize_t>(N), static_cast<py::ssize_t>(k)});
  std::uint64_t* out = mode_out.mutable_data();
  std::memset(out, 0, N * k * sizeof(std::uint64_t));
  std::size_t row = 0;
  for (const ChunkModes& m : modes) {
    const ContactMask* next = m.masks.data();
    for (const std::uint32_t c : m.counts) {
      std::copy(next, next + c, out + row * k);
      next += c;
      ++row;
    }
  }
  return py::make_tuple(closed, mode_out, eps);
}

}  // namespace

void bind_fc_batch(py::module_& m) {
  m.def("fc_batch", &fc_batch, py::arg("shape"), py::arg("mu"), py::arg("contacts"),
        py::arg("threads") = 0,
        "(force_closure (N,) bool, modes (N, k) uint64 ContactMasks, epsilon (N,) float64) of "
        "every row of an (N, n) array of contacts, each fc's.");
}

}  // namespace fingergait::python
