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
// number n ≥ 1 of fingers (trajectory_columns), or one of the older layouts earlier writers
// wrote (TrajectoryLayout), and every line holds one cell per column of its layout. Numbers
// are read with std::from_chars, so a number written shortest round-trip reads back as the
// same double, bit for bit. Refused with an InputError that names the file, the line and the
// column: a header of no layout (the message as for the current one, or for the older layout
// whose column count it has), a wrong cell count, a malformed or non-finite number (clearance
// alone may be "inf": no pair of bodies to measure), phase not a non-negative integer, kind
// not roll/gait/slide, contact and fc not 0/1, u or vt empty when in contact or written when
// not, holding_force (a number ≥ 0 or inf) empty in a slide row or written in another,
// mu_critical not a number ≥ 0 or inf, modes not digit groups separated by single spaces, a
// carriage return, an empty line, a last line without its newline.
//
// A file of an older layout is read into the current scheme (TrajectoryTable::columns is
// always trajectory_columns(n)), the columns it lacks filled in:
//   * vt1 … vtn (first layout): "0" where the finger touches in a roll or gait row, since every
//     contact of those phases rolls (the writer writes 0 there); empty where it does not
//     touch; not recorded in a slide row (which finger slid, and how fast, is not in the file).
//   * holding_force (first layout): empty in a roll or gait row, as the writer leaves it; not
//     recorded in a slide row.
//   * mu_critical (first and second layouts): not recorded. It is not recomputed: the file
//     alone has no curve to compute it from, and a value presented as the run's would be a
//     claim the run never made.
//   * grip_force and torque1 … torquen (first three layouts): empty, as in a run without a
//     load, which every run of those writers was (loads came with these columns).
// A cell not recorded has empty text and the value NaN (Cell::recorded), which no cell of a
// file ever has (a NaN in a file is refused); compare leaves it out and says which columns it
// could not compare, and trajectory_rows gives NaN for a slip or mu_critical not recorded and
// no holding_force for one.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fingergait/sim/trajectory.h"

namespace fingergait::record {

// trajectory.csv's text for the rows of `trajectory`, a hand of `fingers` fingers (the
// current layout).
std::string trajectory_csv(const sim::Trajectory& trajectory, int fingers);

// The column layouts trajectory.csv has had, oldest first, as the writer's git history shows
// them; the writer writes kCurrentLayout, the reader reads them all.
enum class TrajectoryLayout : std::uint8_t {
  // dfbf975 (2026-12-12) to 4cbba18 (2026-12-15): t, phase, kind, x, y, theta, q, contact,
  // u, fc, modes, epsilon, clearance, residual.
  rolls,
  // d763d98 (2026-12-15) to d3f5015 (2026-12-23): vt1 … vtn after u, holding_force last.
  slip,
  // 7a8c75d to e726922 (2026-12-23): mu_critical last.
  mu_critical,
  // 3ffdf1c (2026-12-23) on: grip_force, torque1 … torquen last.
  loads,
};
constexpr TrajectoryLayout kCurrentLayout = TrajectoryLayout::loads;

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

// The column names of a layout for a hand of `fingers` fingers, in order, and their kinds
// (kCurrentLayout: the writer's).
std::vector<std::string> trajectory_columns(int fingers, TrajectoryLayout layout = kCurrentLayout);
std::vector<ColumnKind> trajectory_column_kinds(int fingers,
                                                TrajectoryLayout layout = kCurrentLayout);

// One cell: the text as written and, for a numeric cell, its value (0 for an empty u and
// for the text columns; for kind, the PhaseKind's value: roll 0, gait 1, slide 2, which
// trajectory_rows reads, so a table made by hand sets it with the text).
struct Cell {
  std::string text;
  double value = 0.0;

  // False for a cell that a file of an older layout does not hold (value NaN).
  bool recorded() const { return !std::isnan(value); }
};

struct TrajectoryTable {
  std::string source;  // the file name, for messages
  int fingers = 0;
  TrajectoryLayout layout = kCurrentLayout;  // the file's; its rows are in the current scheme
  std::vector<std::string> columns;          // trajectory_columns(fingers)
  std::vector<ColumnKind> kinds;             // column_kind of each column
  std::vector<std::vector<Cell>> rows;       // rows[i][j]: data row i (line i + 2), column j

  // The index of a column, or npos.
  std::size_t column(std::string_view name) const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

// Parses the text of a trajectory.csv; `source` names it in error messages.
TrajectoryTable parse_trajectory_csv(std::string_view text, const std::string& source);
// Reads and parses a file (InputError naming the path when it cannot be read).
TrajectoryTable read_trajectory_csv(const std::filesystem::path& path);

// The trajectory rows of a table: slip from the vt columns (0 where empty), holding_force
// from its column where written; ψ, which the file does not hold, is 0. A cell not recorded
// (an older layout) gives NaN: a slip of a slide row of the first layout (figures then draw
// no slip or friction arrow), mu_critical of the first two layouts. Throws InputError
// naming the table's source for a modes cell that names a finger the hand does not have.
std::vector<sim::TrajectoryRow> trajectory_rows(const TrajectoryTable& table);

}  // namespace fingergait::record
