// The record of a run in its directory, as `fingergait run` writes it (and `plan`, and the
// Python package's Run.write): DIR/trajectory.csv (trajectory_csv.h), DIR/summary.json
// (summary.h) and DIR/scenario.yaml, the resolved scenario under a one-line comment, from
// which `fingergait run` reproduces trajectory.csv byte for byte and `render` reads the
// model; read_run_record reads a run directory back. The figures of a run are
// figures/run_figures.h's.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::record {

// Writes the three files into `dir` (which must exist), each atomically (core/io.h).
// wall_s: the run's wall time, summary.json's wall_s. Throws InputError naming a file that
// cannot be written, EnvironmentError (core/error.h) when the medium fails (a full disk).
void write_run_record(const std::filesystem::path& dir, const sim::Scenario& scenario,
                      const sim::RunResult& result, double wall_s);

// Whether `rows` can be a trajectory of `scenario`: each row of its number of fingers, at a
// finite time that does not go back, in one of its phases and of that phase's kind. Throws
// InputError "the row at t = T …: why (its trajectory and scenario disagree)" at the first
// row that cannot, or "the trajectory has no rows".
void check_rows_match(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows);

// A recorded run, read back from its directory (for drawing it again, `render`): the scenario from
// DIR/scenario.yaml (the resolved scenario the run wrote) and the rows of
// DIR/trajectory.csv (ψ = 0, trajectory_rows). Throws InputError when scenario.yaml is
// missing, either file is bad, the two disagree on the number of fingers, there are no
// rows, or a row does not match the scenario (check_rows_match), naming trajectory.csv.
struct RecordedRun {
  sim::Scenario scenario;
  std::vector<sim::TrajectoryRow> rows;
};
RecordedRun read_run_record(const std::filesystem::path& dir);

// scenario.yaml's text: the comment line and scenario_to_yaml(scenario).
std::string scenario_record_yaml(const sim::Scenario& scenario);

}  // namespace fingergait::record
