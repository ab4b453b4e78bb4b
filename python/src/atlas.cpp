// atlas: the FC contact modes of every cell of a C_2 map or a C_3 volume or slice
// (core/atlas.h: compute_atlas, as `fingergait atlas` computes atlas.npy), as a uint8 array
// that Python owns, computed with the GIL released.
#include "fingergait/core/atlas.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "checks.h"
#include "fingergait/core/curve.h"
#include "interrupt.h"
#include "shape.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

struct Abandoned {};  // thrown from the progress callback on Ctrl-C

py::array_t<std::uint8_t> atlas(const py::object& obj, double mu, int fingers, int res,
                                std::optional<double> u3, int threads) {
  const std::shared_ptr<const Curve> curve = curve_arg(obj, "obj");
  checked_mu(mu);
  AtlasRequest req;
  req.fingers = fingers;
  req.res = res;
  if (u3) req.slice_u3 = checked_number(*u3, "u3");
  if (threads < 0)
    throw InputError("threads: must be 0 (all) or more, got " + std::to_string(threads));
  req.threads = threads;

  SignalPoll signals;
  std::optional<Atlas> computed;
  {
    const py::gil_scoped_release release;
    try {
      computed = compute_atlas(*curve, mu, req, [&](double) {
        if (signals.poll()) throw Abandoned{};
      });
    } catch (const Abandoned&) {
    }
  }
  signals.rethrow_if_interrupted();
  const Atlas& a = *computed;
  std::vector<py::ssize_t> shape(a.shape.begin(), a.shape.end());
  py::array_t<std::uint8_t> out(shape);
  std::memcpy(out.mutable_data(), a.cells.data(), a.cells.size());
  return out;
}

}  // namespace

void bind_atlas(py::module_& m) {
  m.def("atlas", &atlas, py::arg("obj"), py::arg("mu"), py::arg("fingers"), py::arg("res"),
        py::arg("u3") = py::none(), py::arg("threads") = 0,
        "The atlas of C_2 or C_3 as a uint8 array in atlas.npy's layout (core/atlas.h).");
}

}  // namespace fingergait::python
