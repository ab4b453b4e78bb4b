// The object of a query, parsed once: fingergait._fingergait.Shape holds the curve of a SPEC
// (core/curve.h: parse_object_spec), which the package's fg.Shape wraps. Every function that
// takes an object accepts either a SPEC string or a Shape (curve_arg), so that a Python user
// who asks many questions of one object pays the parse (a points file's spline, ρ's search,
// the convexity check: most of fg.fc's 221 µs) once.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "fingergait/core/curve.h"

namespace fingergait::python {

struct ShapeHandle {
  std::shared_ptr<const Curve> curve;
};

// The curve of `obj`: a ShapeHandle's, or a str parsed as a SPEC (InputError for a bad one);
// anything else is a TypeError naming `what`.
std::shared_ptr<const Curve> curve_arg(const pybind11::handle& obj, const char* what);

}  // namespace fingergait::python
