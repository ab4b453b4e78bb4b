// fc and fc_wrenches: the force-closure verdict, FC contact modes and margin of one grasp,
// computed as `fingergait fc` computes them (cli/fc_command.cpp), and the verdict for
// arbitrary wrenches (`fingergait fc --wrenches`).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "bindings.h"
#include "checks.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/wrench.h"
#include "shape.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

// (force_closure, modes as tuples of fingers numbered from 1, epsilon).
std::tuple<bool, py::list, double> fc(const py::object& obj, double mu,
                                      const std::vector<double>& contacts) {
  const std::shared_ptr<const Curve> curve = curve_arg(obj, "obj");
  checked_mu(mu);
  check_contacts(contacts, "contacts");
  const std::vector<Wrench> w = grasp_map(*curve, contacts, mu);
  const bool closed = force_closure(w);
  const std::vector<ContactMask> modes = closed ? fc_grasp_id(w) : std::vector<ContactMask>{};
  const double eps = epsilon_l1(w, curve->max_radius());
  py::list mode_list;
  for (const ContactMask mode : modes) {
    const std::vector<int> c = contacts_of(mode);
    py::tuple t(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) t[k] = c[k] + 1;
    mode_list.append(t);
  }
  return {closed, mode_list, eps};
}

bool fc_wrenches(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw InputError("wrenches: expected an (m, 3) array of rows fx, fy, tau, got shape " + [&] {
      std::string s = "(";
      for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
      return s + (a.ndim() == 1 ? ",)" : ")");
    }());
  const py::ssize_t m = a.shape(0);
  if (m == 0) throw InputError("wrenches: no wrenches");
  const auto v = a.unchecked<2>();
  std::vector<Wrench> w(static_cast<std::size_t>(m));
  for (py::ssize_t i = 0; i < m; ++i) {
    for (py::ssize_t k = 0; k < 3; ++k)
      if (!std::isfinite(v(i, k)))
        throw InputError("wrenches: row " + std::to_string(i) + " is not finite");
    w[static_cast<std::size_t>(i)] = Wrench(v(i, 0), v(i, 1), v(i, 2));
  }
  const py::gil_scoped_release release;
  return force_closure(w);
}

}  // namespace

void bind_fc(py::module_& m) {
  m.def(
      "fc", &fc, py::arg("obj"), py::arg("mu"), py::arg("contacts"),
      "(force_closure, modes, epsilon) of the grasp of OBJ (a SPEC or a Shape) at contacts u with "
      "friction mu, as `fingergait fc` computes them.");
  m.def("fc_wrenches", &fc_wrenches, py::arg("wrenches"),
        "Force closure of an (m, 3) array of wrenches (fx, fy, tau), decided exactly.");
}

}  // namespace fingergait::python
