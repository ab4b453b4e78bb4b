// summary.json, the report of a run (`fingergait run`, `plan`): written and read here, next
// to trajectory.csv's writer and reader (trajectory_csv.h). Each field is listed
// once, in the table of RunSummary or of its part in record/src/summary.cpp (field_table.h, the
// mechanism of the scenario YAML's tables), and that one table drives both, so the two cannot
// drift apart.
//
// The file, in this order (numbers in nlohmann::json's shortest round-trip form):
//   object (the SPEC), mu, fingers [{base [x, y, θ], links [l1, l2, l3], link_width,
//   tip_radius}], phases [{kind "roll"|"gait"|"slide", t_start, t_end, finger (gaits and
//   slides, from 1), stopped_by, rotation and translation [x, y] (rolls and slides),
//   joint_speed_first, joint_speed_last}], final_theta,
//   steps, rhs_evals, events [{t, phase, cause}], max_residual, min_clearance,
//   min_clearance_rolls, min_clearance_gaits, mu_critical,
//   mu_margin (each where finite), wall_s, rows,
//   clearance_queries, curve_deviation, frames, failure (null or {t, phase, cause, kind}).
// wall_s is the measured wall time, the one field that is not deterministic.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"

namespace fingergait::record {

struct RunSummary {
  struct Finger {
    std::array<double, 3> base{};   // x, y, θ (rad) of the base in the world
    std::array<double, 3> links{};  // lengths
    double link_width = 0.0;
    double tip_radius = 0.0;
  };
  struct Phase {
    std::string kind;  // "roll", "gait" or "slide"
    double t_start = 0.0, t_end = 0.0;
    std::optional<int> finger;                         // a gait's or slide's finger, from 1
    std::string stopped_by;                            // "end" or the event that stopped it
    std::optional<double> rotation;                    // a roll's or slide's rotation (rad)
    std::optional<std::array<double, 2>> translation;  // and translation
    // The largest joint speed in the phase's first and last rows (rad/s; sim/trajectory.h:
    // PhaseRecord); absent only in a summary written before they were recorded.
    std::optional<double> joint_speed_first, joint_speed_last;
  };
  struct Event {
    double t = 0.0;
    int phase = 0;
    std::string cause;
  };
  struct Failure {
    double t = 0.0;
    int phase = 0;
    std::string cause;
    std::string kind;  // failure.h: to_string(FailureKind)
  };

  std::string object;  // the object's SPEC
  double mu = 0.0;
  std::vector<Finger> fingers;
  std::vector<Phase> phases;
  double final_theta = 0.0;
  long steps = 0;
  long rhs_evals = 0;
  std::vector<Event> events;
  double max_residual = 0.0;
  double min_clearance = 0.0;
  // The smallest clearance over the rows of rolls and slides (the object moving, held) and
  // over those of gaits (a finger carried through free space, where the planner's transfers
  // may pass closer than the rolls' threshold); absent without such rows.
  std::optional<double> min_clearance_rolls, min_clearance_gaits;
  // The friction the run needs: the largest mu_critical over its rows (sim/trajectory.h), and
  // its friction margin mu / mu_critical; each absent where it is not finite (a row that is
  // force-closure at no μ, or mu_critical 0).
  std::optional<double> mu_critical, mu_margin;
  double wall_s = 0.0;
  std::size_t rows = 0;
  long clearance_queries = 0;
  double curve_deviation = 0.0;
  int frames = 0;
  std::optional<Failure> failure;  // written as null when the run succeeded
};

// The summary of a run of `scenario`, which took wall_s seconds.
RunSummary run_summary(const sim::Scenario& scenario, const sim::RunResult& result, double wall_s);

// summary.json's text (two-space indents, a final newline).
std::string summary_json(const RunSummary& summary);

// Parses summary.json's text; `source` names it in messages. Throws InputError naming the
// source and the field ("phases[2].t_end: expected a number") for text that is not JSON, a
// missing or mistyped field, or a key that is not a field.
RunSummary parse_summary_json(std::string_view text, const std::string& source);
// Reads a file (at most 16 MiB; InputError naming the path when it cannot be read).
RunSummary read_summary_json(const std::filesystem::path& path);

}  // namespace fingergait::record
