// Shape: a parsed SPEC (shape.h), with the curve's differential geometry (core/curve.h)
// evaluated at an array of parameters u of any shape: p(u) and the unit tangent and inward
// normal as arrays of shape u.shape + (2,), κ(u) of shape u.shape. Every u must be finite and
// at most 1e6 in magnitude (checks.h: checked_number), an InputError naming its index
// otherwise; the GIL is released while the values are computed. Two Shapes are equal when
// they are the same curve (core/curve.h: same_curve), and hash alike then.
#include "shape.h"

#include <pybind11/numpy.h>

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "bindings.h"
#include "checks.h"
#include "fingergait/core/error.h"

namespace fingergait::python {

namespace py = pybind11;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::shared_ptr<const Curve> curve_arg(const py::handle& obj, const char* what) {
  if (py::isinstance<ShapeHandle>(obj)) return obj.cast<const ShapeHandle&>().curve;
  if (py::isinstance<py::str>(obj)) return parse_object_spec(obj.cast<std::string>());
  throw py::type_error(std::string(what) + ": expected a SPEC string or a Shape, got " +
                       std::string(py::str(obj.get_type().attr("__name__"))));
}

namespace {

// "u[2, 1]" for the flat index 5 of an array of shape (3, 2); "u" for a 0-d array.
std::string index_name(const DoubleArray& a, py::ssize_t flat) {
  if (a.ndim() == 0) return "u";
  std::vector<py::ssize_t> index(static_cast<std::size_t>(a.ndim()));
  for (py::ssize_t d = a.ndim() - 1; d >= 0; --d) {
    index[static_cast<std::size_t>(d)] = flat % a.shape(d);
    flat /= a.shape(d);
  }
  std::string s = "u[";
  for (std::size_t d = 0; d < index.size(); ++d) s += (d ? ", " : "") + std::to_string(index[d]);
  return s + "]";
}

void check_parameters(const DoubleArray& u) {
  const double* v = u.data();
  for (py::ssize_t i = 0; i < u.size(); ++i)
    if (!std::isfinite(v[i]) || std::fabs(v[i]) > 1e6) checked_number(v[i], index_name(u, i));
}

// f(u) -> Vec2 at every u: an array of shape u.shape + (2,).
template <class F>
py::array_t<double> vectors_at(const DoubleArray& u, F f) {
  check_parameters(u);
  std::vector<py::ssize_t> shape(u.shape(), u.shape() + u.ndim());
  shape.push_back(2);
  py::array_t<double> out(shape);
  const double* in = u.data();
  double* o = out.mutable_data();
  const py::ssize_t n = u.size();
  const py::gil_scoped_release release;
  for (py::ssize_t i = 0; i < n; ++i) {
    const Vec2 v = f(in[i]);
    o[2 * i] = v.x();
    o[2 * i + 1] = v.y();
  }
  return out;
}

// A hash consistent with same_curve: of the kind and the definition (-0 as 0, which
// compares equal to it).
std::size_t curve_hash(const Curve& curve) {
  const std::string& spec = curve.spec();
  std::size_t h = std::hash<std::string_view>{}(std::string_view(spec).substr(0, spec.find(':')));
  for (const double x : curve.definition()) {
    h ^= std::hash<double>{}(x == 0.0 ? 0.0 : x) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  }
  return h;
}

py::array_t<double> curvatures_at(const Curve& curve, const DoubleArray& u) {
  check_parameters(u);
  py::array_t<double> out(std::vector<py::ssize_t>(u.shape(), u.shape() + u.ndim()));
  const double* in = u.data();
  double* o = out.mutable_data();
  const py::ssize_t n = u.size();
  const py::gil_scoped_release release;
  for (py::ssize_t i = 0; i < n; ++i) o[i] = curve.curvature(in[i]);
  return out;
}

}  // namespace

void bind_shape(py::module_& m) {
  py::class_<ShapeHandle>(m, "Shape",
                          "An object's curve parsed once from its SPEC; fingergait.Shape wraps it.")
      .def(py::init([](const std::string& spec) { return ShapeHandle{parse_object_spec(spec)}; }),
           py::arg("spec"))
      .def_property_readonly("spec", [](const ShapeHandle& s) { return s.curve->spec(); })
      .def_property_readonly("max_radius",
                             [](const ShapeHandle& s) { return s.curve->max_radius(); })
      .def_property_readonly("perimeter", [](const ShapeHandle& s) { return s.curve->perimeter(); })
      .def(
          "__eq__",
          [](const ShapeHandle& a, const ShapeHandle& b) { return same_curve(*a.curve, *b.curve); },
          py::is_operator(), "The same curve: kind and definition (core/curve.h: same_curve).")
      .def("__hash__", [](const ShapeHandle& s) { return curve_hash(*s.curve); })
      .def(
          "points",
          [](const ShapeHandle& s, const DoubleArray& u) {
            return vectors_at(u, [&](double x) { return s.curve->point(x); });
          },
          py::arg("u"), "p(u), shape u.shape + (2,).")
      .def(
          "tangents",
          [](const ShapeHandle& s, const DoubleArray& u) {
            return vectors_at(u, [&](double x) { return s.curve->tangent(x); });
          },
          py::arg("u"), "The unit tangents t(u), shape u.shape + (2,).")
      .def(
          "normals",
          [](const ShapeHandle& s, const DoubleArray& u) {
            return vectors_at(u, [&](double x) { return s.curve->inward_normal(x); });
          },
          py::arg("u"), "The inward unit normals n(u), shape u.shape + (2,).")
      .def(
          "curvatures",
          [](const ShapeHandle& s, const DoubleArray& u) { return curvatures_at(*s.curve, u); },
          py::arg("u"), "The curvatures κ(u), shape u.shape.");
}

}  // namespace fingergait::python
