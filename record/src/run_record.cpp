#include "fingergait/record/run_record.h"

#include <string>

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

}  // namespace fingergait::record
