// fingergait._fingergait: the C++ half of the Python package (python/fingergait/ is the
// other). Every function copies its results into arrays and objects that Python owns,
// releases the GIL while it computes, and lets no C++ exception through (errors.cpp).
#include <pybind11/pybind11.h>

#include <cstdlib>

#include "bindings.h"

PYBIND11_MODULE(_fingergait, m) {
  // fingergait draws on all cores itself, one GL context a thread; llvmpipe's own
  // rasteriser threads would only compete with them (the CLI sets the same, cli/main.cpp).
  ::setenv("LP_NUM_THREADS", "0", 0);
  m.doc() =
      "The compiled core of fingergait: force closure, atlases, runs, plans and figures. Use it "
      "through the package `fingergait`, whose functions wrap these.";
  fingergait::python::bind_errors(m);
  fingergait::python::bind_shape(m);
  fingergait::python::bind_fc(m);
  fingergait::python::bind_fc_batch(m);
  fingergait::python::bind_mu_critical(m);
  fingergait::python::bind_atlas(m);
  fingergait::python::bind_run(m);
  fingergait::python::bind_plan(m);
  fingergait::python::bind_render(m);
  fingergait::python::bind_export(m);
  fingergait::python::bind_view(m);
}
