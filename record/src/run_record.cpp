#include "fingergait/record/run_record.h"

#include <filesystem>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/summary.h"
#include "fingergait/record/trajectory_csv.h"

namespace fingergait::record {

using namespace fingergait::sim;  // the scenario and run types the files hold

std::string scenario_record_yaml(const Scenario& scenario) {
  return "# The scenario of this run: `fingergait run` on this file reproduces "
         "trajectory.csv byte for byte.\n" +
         scenario_to_yaml(scenario);
}

void write_run_record(const std::filesystem::path& dir, const Scenario& scenario,
                      const RunResult& result, double wall_s) {
  write_file_atomic(
      dir / "trajectory.csv",
      trajectory_csv(result.trajectory, static_cast<int>(scenario.model.fingers.size())));
  write_file_atomic(dir / "summary.json", summary_json(run_summary(scenario, result, wall_s)));
  write_file_atomic(dir / "scenario.yaml", scenario_record_yaml(scenario));
}

RecordedRun read_run_record(const std::filesystem::path& dir) {
  const std::filesystem::path scenario_file = dir / "scenario.yaml";
  if (!std::filesystem::exists(scenario_file))
    throw InputError(scenario_file.string() +
                     ": missing (a run directory records its scenario there; run it again "
                     "to record it)");
  RecordedRun run;
  run.scenario = load_scenario(scenario_file.string());
  const Model& model = run.scenario.model;
  const TrajectoryTable table = read_trajectory_csv(dir / "trajectory.csv");
  if (table.fingers != static_cast<int>(model.fingers.size()))
    throw InputError((dir / "trajectory.csv").string() + ": " + std::to_string(table.fingers) +
                     " fingers, but scenario.yaml has " + std::to_string(model.fingers.size()));
  if (table.rows.empty()) throw InputError((dir / "trajectory.csv").string() + ": no rows");
  run.rows = trajectory_rows(table);
  return run;
}

}  // namespace fingergait::record
