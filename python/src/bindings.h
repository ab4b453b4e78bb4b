// The parts of the extension module fingergait._fingergait, one a source file, each adding
// its functions and classes to the module (module.cpp calls them in order).
#pragma once

#include <pybind11/pybind11.h>

namespace fingergait::python {

void bind_errors(pybind11::module_& m);       // errors.cpp: C++ exceptions to Python's
void bind_shape(pybind11::module_& m);        // shape.cpp: Shape (shape.h), before its users
void bind_fc(pybind11::module_& m);           // fc.cpp: fc, fc_wrenches
void bind_fc_batch(pybind11::module_& m);     // fc_batch.cpp: fc_batch
void bind_mu_critical(pybind11::module_& m);  // mu_critical.cpp: mu_critical, mu_critical_batch
void bind_atlas(pybind11::module_& m);        // atlas.cpp: atlas
void bind_run(pybind11::module_& m);          // run.cpp: Scenario, load_scenario, run, RunHandle
void bind_plan(pybind11::module_& m);         // plan.cpp: plan
void bind_render(pybind11::module_& m);       // render.cpp: render
void bind_export(pybind11::module_& m);       // export.cpp: export_mujoco, write_mujoco
void bind_view(pybind11::module_& m);         // view.cpp: view

}  // namespace fingergait::python
