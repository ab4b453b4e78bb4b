// fingergait export: a run directory (run's or plan's output) in another engine's terms.
// --mujoco OUT: OUT/model.xml and OUT/ctrl.csv (mjcf/mujoco_export.h), replayed in MuJoCo
// by the protocol stated there and in the README. Also the export that run and plan share
// (commands.h).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/output_dir.h"
#include "fingergait/mjcf/mujoco_export.h"
#include "fingergait/record/run_record.h"

namespace fingergait::cli {

void write_mujoco_export(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows,
                         const std::string& staging, const std::string& shown) {
  const mjcf::MujocoExport exported = mjcf::export_mujoco(scenario, rows);
  mjcf::write_mujoco(staging, exported);
  std::string caveats;
  if (exported.unheld_rows > 0)
    caveats += "; " + std::to_string(exported.unheld_rows) + " rows without a squeeze";
  if (exported.over_limit_rows > 0)
    caveats += "; " + std::to_string(exported.over_limit_rows) + " rows past a max_normal_force";
  std::printf(
      "wrote %s/model.xml (MuJoCo: %zu-vertex object) and ctrl.csv (%zu rows; planned normal "
      "forces up to %s, cone margin %s%s)\n",
      shown.c_str(), exported.mesh_vertices, exported.ctrl_rows,
      format_significant(exported.largest_normal_force, 4).c_str(),
      format_significant(exported.least_cone_margin, 3).c_str(), caveats.c_str());
}

namespace {

struct ExportOptions {
  std::string rundir;
  std::string mujoco;
};

int run_export(const ExportOptions& opt) {
  if (opt.mujoco.empty()) throw InputError("export: name what to write (--mujoco OUT)");
  const std::filesystem::path dir(opt.rundir);
  if (!std::filesystem::is_directory(dir))
    throw InputError("RUNDIR '" + opt.rundir + "' is not a directory");
  OutputDir out(opt.mujoco, "--mujoco");  // an unwritable OUT is refused before any reading
  const record::RecordedRun recorded = record::read_run_record(dir);
  write_mujoco_export(recorded.scenario, recorded.rows, out.staging().string(), opt.mujoco);
  out.commit();
  return 0;
}

}  // namespace

Command add_export_command(CLI::App& app) {
  auto opt = std::make_shared<ExportOptions>();
  CLI::App* e = app.add_subcommand(
      "export", "Write a run (RUNDIR/scenario.yaml and trajectory.csv) for another engine");
  e->add_option("rundir", opt->rundir, "Directory of a run (fingergait run or plan --out)")
      ->required();
  e->add_option("--mujoco", opt->mujoco,
                "Write OUT/model.xml (MJCF) and OUT/ctrl.csv (joint targets) for MuJoCo");
  return [e, opt] { return e->parsed() ? run_export(*opt) : -1; };
}

}  // namespace fingergait::cli
