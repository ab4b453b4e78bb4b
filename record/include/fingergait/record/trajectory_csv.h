// trajectory.csv, the rows of a run (sim/trajectory.h's Trajectory): written, read back and
// turned into rows again, the one home of the file's column scheme.
//
// The file: the header and one line per row, every number in shortest round-trip form
// (core/io.h: format_double):
//   t, phase, kind, x, y, theta, q1_1 … qn_3, contact1 … contactn, u1 … un, vt1 … vtn, fc,
//   modes, epsilon, clearance, residual, holding_force, mu_critical, grip_force, torque1 …
//   torquen
// kind is roll, gait or slide; ui and vti (the slip velocity, 0 for a rolling contact) are
// written when finger i is in contact and empty when it is not; holding_force is written in
// slide rows (inf when the holders are not force-closure) and empty in the others;
// mu_critical (sim/trajectory.h) is written in every row, inf where no μ makes the contacts
// force-closure; grip_force and torquei (sim/load.h) in every row of a run with a load (inf
// where a load is not held), empty in a run without one.
//
// The reader is strict. The header must be exactly the writer's column scheme for some
// number n ≥ 1 of fingers (trajectory_columns), and every line holds one cell per column.
// Numbers are read with std::from_chars, so a number written shortest round-trip reads back
// as the same double, bit for bit. Refused with an InputError that names the file, the line
// and the column: a wrong header, a wrong cell count, a malformed or non-finite number
// (clearance alone may be "inf": no pair of bodies to measure), phase not a non-negative
// integer, kind not roll/gait/slide, contact and fc not 0/1, u or vt empty when in contact or
// written when not, holding_force (a number ≥ 0 or inf) empty in a slide row or written in
// another, mu_critical not a number ≥ 0 or inf, modes not digit groups separated by single spaces,
// a carriage return, an empty line, a last line without its newline.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fingergait/sim/trajectory.h"

namespace fingergait::record {

// trajectory.csv's text for the rows of `trajectory`, a hand of `fingers` fingers.
std::string trajectory_csv(const sim::Trajectory& trajectory, int fingers);

// What a column holds, which decides how it is read and compared.
enum class ColumnKind {
  time,           // t
  phase,          // phase: exact
  kind,           // kind: exact
  pose,           // x, y, theta
  joint,          // qi_j
  contact,        // contacti: exact
  parameter,      // ui, empty when not in contact
  fc,             // fc: exact
  modes,          // modes: exact
  epsilon,        // epsilon
  clearance,      // clearance (Box2D computes it in float)
  residual,       // residual
  slip,           // vti, empty when not in contact
  holding_force,  // holding_force, empty except in a slide row; may be inf
  mu_critical,    // mu_critical, ≥ 0; may be inf
  grip_force,     // grip_force, ≥ 0 or inf; empty without a load
  torque,         // torquei, ≥ 0 or inf; empty without a load
};

// The writer's column names for a hand of `fingers` fingers, in order, and their kinds.
std::vector<std::string> trajectory_columns(int fingers);
std::vector<ColumnKind> trajectory_column_kinds(int fingers);

// One cell: the text as written and, for a numeric cell, its value (0 for an empty u and
// for the text columns; for kind, the PhaseKind's value: roll 0, gait 1, slide 2, which
// trajectory_rows reads, so a table made by hand sets it with the text).
struct Cell {
  std::string text;
  double value = 0.0;
};

struct TrajectoryTable {
  std::string source;  // the file name, for messages
  int fingers = 0;
  std::vector<std::string> columns;     // trajectory_columns(fingers)
  std::vector<ColumnKind> kinds;        // column_kind of each column
  std::vector<std::vector<Cell>> rows;  // rows[i][j]: data row i (line i + 2), column j

  // The index of a column, or npos.
  std::size_t column(std::string_view name) const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

// Parses the text of a trajectory.csv; `source` names it in error messages.
TrajectoryTable parse_trajectory_csv(std::string_view text, const std::string& source);
// Reads and parses a file (InputError naming the path when it cannot be read).
TrajectoryTable read_trajectory_csv(const std::filesystem::path& path);

// The trajectory rows of a table: slip from the vt columns (0 where empty), holding_force
// from its column where written; ψ, which the file does not hold, is 0. Throws InputError
// naming the table's source for a modes cell that names a finger the hand does not have.
std::vector<sim::TrajectoryRow> trajectory_rows(const TrajectoryTable& table);

}  // namespace fingergait::record
