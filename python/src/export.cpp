// export_mujoco and Run.write_mujoco: a run as a MuJoCo model and control sequence, as
// `fingergait export DIR --mujoco OUT` writes it (mjcf/mujoco_export.h), staged beside OUT
// and moved in when complete.
#include <filesystem>
#include <string>

#include "bindings.h"
#include "fingergait/core/error.h"
#include "fingergait/core/output_dir.h"
#include "fingergait/mjcf/mujoco_export.h"
#include "fingergait/record/run_record.h"
#include "run.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

void write_export(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows,
                  OutputDir& out) {
  mjcf::write_mujoco(out.staging(), mjcf::export_mujoco(scenario, rows));
  out.commit();
}

void export_dir(const std::string& path, const std::string& out_path) {
  const py::gil_scoped_release release;
  OutputDir out(out_path, "out");
  if (!std::filesystem::is_directory(path))
    throw InputError("path '" + path + "' is not a directory");
  const record::RecordedRun recorded = record::read_run_record(path);
  write_export(recorded.scenario, recorded.rows, out);
}

void export_run(const RunHandle& h, const std::string& out_path) {
  const py::gil_scoped_release release;
  if (h.result.trajectory.rows.empty()) throw InputError("the run has no rows to export");
  OutputDir out(out_path, "out");
  write_export(*h.scenario, h.result.trajectory.rows, out);
}

}  // namespace

void bind_export(py::module_& m) {
  m.def("export_mujoco", &export_dir, py::arg("path"), py::arg("out"),
        "Writes OUT/model.xml and OUT/ctrl.csv of a run directory, as `fingergait export "
        "--mujoco` does.");
  m.def("write_mujoco", &export_run, py::arg("run"), py::arg("out"),
        "Writes OUT/model.xml and OUT/ctrl.csv of a run handle.");
}

}  // namespace fingergait::python
