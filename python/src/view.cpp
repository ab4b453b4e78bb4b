// view: DIR/view.html (figures/view_page.h), the page that plays a recorded run, from its
// scenario.yaml, trajectory.csv and, where present, plan.json, as `fingergait view` writes it.
#include <filesystem>
#include <string>

#include "bindings.h"
#include "fingergait/core/error.h"
#include "fingergait/figures/view_page.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

std::string view_dir(const std::string& path, const std::string& out) {
  const std::string file = out.empty() ? (std::filesystem::path(path) / "view.html").string() : out;
  {
    const py::gil_scoped_release release;
    if (!std::filesystem::is_directory(path))
      throw InputError("path '" + path + "' is not a directory");
    if (std::filesystem::is_directory(file))
      throw InputError("out '" + file + "' is a directory, not a file");
    figures::write_view(path, file);
  }
  return file;
}

}  // namespace

void bind_view(py::module_& m) {
  m.def("view", &view_dir, py::arg("path"), py::arg("out"),
        "Writes the view page of a run directory, as `fingergait view` does; returns its path.");
}

}  // namespace fingergait::python
