#include "fingergait/record/run_record.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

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

void check_rows_match(const Scenario& scenario, const std::vector<TrajectoryRow>& rows) {
  if (rows.empty()) throw InputError("the trajectory has no rows");
  const std::size_t n = scenario.model.fingers.size();
  const std::string disagree = " (its trajectory and scenario disagree)";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const TrajectoryRow& row = rows[r];
    const std::string at = "the row at t = " + format_double(row.t);
    if (row.q.size() != n || row.contacts.size() != n)
      throw InputError(at + " has " + std::to_string(row.q.size()) + " fingers, but the scenario " +
                       std::to_string(n) + disagree);
    if (!std::isfinite(row.t) || (r > 0 && row.t < rows[r - 1].t))
      throw InputError(at + ": its time is not finite or goes back");
    if (row.phase < 0 || static_cast<std::size_t>(row.phase) >= scenario.phases.size())
      throw InputError(at + " has phase " + std::to_string(row.phase) + ", but the scenario has " +
                       std::to_string(scenario.phases.size()) + " phases" + disagree);
    const PhaseKind kind = kind_of(scenario.phases[static_cast<std::size_t>(row.phase)]);
    if (kind != row.kind)
      throw InputError(at + " is a " + std::string(to_string(row.kind)) + " row of phase " +
                       std::to_string(row.phase) + ", which the scenario has as a " +
                       std::string(to_string(kind)) + disagree);
  }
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
  try {
    check_rows_match(run.scenario, run.rows);
  } catch (const InputError& e) {
    throw InputError((dir / "trajectory.csv").string() + ": " + e.what());
  }
  return run;
}

}  // namespace fingergait::record
