// mu_critical and mu_critical_batch: the least friction coefficient μ* at which a grasp's
// contacts are force-closure (core/friction_margin.h: mu_critical(curve, u), searched up to
// kMuCriticalBound = 1e4, +∞ above it), the value a run's rows carry (sim: mu_critical of the
// touching fingers), for one grasp and for every row of an (N, n) array (rows.h).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <span>
#include <vector>

#include "bindings.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/friction_margin.h"
#include "fingergait/core/grasp_modes.h"
#include "rows.h"
#include "shape.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

double mu_critical_one(const py::object& obj, const std::vector<double>& contacts) {
  const std::shared_ptr<const Curve> curve = curve_arg(obj, "obj");
  check_contacts(contacts, "contacts");
  const py::gil_scoped_release release;
  return mu_critical(*curve, contacts);
}

py::array_t<double> mu_critical_batch(const py::object& shape, const ContactArray& contacts,
                                      int threads) {
  const std::shared_ptr<const Curve> curve = curve_arg(shape, "shape");
  const ContactRows rows(contacts);
  resolved_threads(threads);
  py::array_t<double> out(static_cast<py::ssize_t>(rows.rows()));
  double* o = out.mutable_data();
  rows.for_each_row(threads, [&](std::size_t, std::size_t r, std::span<const double> u) {
    o[r] = mu_critical(*curve, u);
  });
  return out;
}

}  // namespace

void bind_mu_critical(py::module_& m) {
  m.def("mu_critical", &mu_critical_one, py::arg("obj"), py::arg("contacts"),
        "The least friction coefficient at which the contacts u of OBJ are force-closure; inf "
        "when none up to 1e4 is (core/friction_margin.h).");
  m.def("mu_critical_batch", &mu_critical_batch, py::arg("shape"), py::arg("contacts"),
        py::arg("threads") = 0, "mu_critical of every row of an (N, n) array of contacts.");
}

}  // namespace fingergait::python
