// render: the frames, contact sheet and cspace.png of a recorded run directory, drawn again
// from its scenario.yaml and trajectory.csv as `fingergait render` does
// (figures/run_figures.h), staged beside the directory and moved in when complete.
#include <pybind11/stl.h>

#include <filesystem>
#include <optional>
#include <string>

#include "bindings.h"
#include "fingergait/core/error.h"
#include "fingergait/core/output_dir.h"
#include "fingergait/figures/run_figures.h"
#include "fingergait/record/run_record.h"
#include "interrupt.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

void render_dir(const std::string& path, int width, int height, std::optional<int> frames,
                bool draw_frames, bool sheet, bool cspace) {
  if (frames && (*frames < 1 || *frames > 10000))
    throw InputError("frames: expected 1 … 10000, got " + std::to_string(*frames));
  if (!draw_frames && !sheet && !cspace) throw InputError("only: nothing to draw");
  SignalPoll signals;
  {
    const py::gil_scoped_release release;
    if (!std::filesystem::is_directory(path))
      throw InputError("path '" + path + "' is not a directory");
    const record::RecordedRun recorded = record::read_run_record(path);
    figures::RunFigures figures;
    figures.count = frames.value_or(recorded.scenario.frames);
    figures.width = width;
    figures.height = height;
    figures.frames = draw_frames;
    figures.sheet = sheet;
    figures.cspace = cspace;
    OutputDir out(path, "path");
    figures::write_run_figures(recorded.scenario, recorded.rows, out.staging(), figures);
    // Ctrl-C while drawing abandons the staged figures: DIR is left as it was.
    if (!signals.poll()) out.commit();
  }
  signals.rethrow_if_interrupted();
}

}  // namespace

void bind_render(py::module_& m) {
  m.def("render", &render_dir, py::arg("path"), py::arg("width"), py::arg("height"),
        py::arg("frames"), py::arg("draw_frames"), py::arg("sheet"), py::arg("cspace"),
        "Draws the figures of a run directory again, as `fingergait render` does.");
}

}  // namespace fingergait::python
