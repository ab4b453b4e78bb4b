// Reading trajectory.csv back and comparing two trajectories cell by cell with per-column
// tolerances: the regression tests on contact trajectories (issue 3) and `fingergait compare`.
//
// The reader is strict. The header must be exactly the writer's column scheme for some
// number n ≥ 1 of fingers (trajectory.h, trajectory_csv):
//   t, phase, kind, x, y, theta, q1_1 … qn_3, contact1 … contactn, u1 … un, fc, modes,
//   epsilon, clearance, residual
// and every line holds one cell per column. Numbers are read with std::from_chars, so a
// number written shortest round-trip reads back as the same double, bit for bit. Refused
// with an InputError that names the file, the line and the column: a wrong header, a wrong
// cell count, a malformed or non-finite number (clearance alone may be "inf": no pair of
// bodies to measure), phase not a non-negative integer, kind not roll/gait, contact and fc
// not 0/1, u empty when in contact or written when not, modes not digit groups separated
// by single spaces, a carriage return, an empty line, a last line without its newline.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fingergait::sim {

// What a column holds, which decides how it is read and compared.
enum class ColumnKind {
  time,       // t
  phase,      // phase: exact
  kind,       // kind: exact
  pose,       // x, y, theta
  joint,      // qi_j
  contact,    // contacti: exact
  parameter,  // ui, empty when not in contact
  fc,         // fc: exact
  modes,      // modes: exact
  epsilon,    // epsilon
  clearance,  // clearance (Box2D computes it in float)
  residual,   // residual
};

// The writer's column names for a hand of `fingers` fingers, in order, and their kinds.
std::vector<std::string> trajectory_columns(int fingers);
std::vector<ColumnKind> trajectory_column_kinds(int fingers);

// One cell: the text as written and, for a numeric cell, its value (0 for an empty u and
// for the text columns; roll = 0, gait = 1 for kind).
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

// A tolerance: numbers a and b agree when |a − b| ≤ abs + rel · max(|a|, |b|), or, when
// floor > 0, when |a| < floor and |b| < floor (used for the residual alone: two residuals
// that are both negligible agree whatever their ratio). abs = rel = floor = 0 is exact.
struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
  double floor = 0.0;
};

// The tolerance of each column kind. Joint angles, pose and contact parameters come from
// CVODE with rtol 1e-10 and agree far better than 1e-7 between builds of the same code;
// the clearance is a Box2D float distance (7 significant digits), so 1e-5; the residual
// is a small quantity whose digits are noise, so it is only checked to stay negligible.
// phase, kind, contact, fc and modes have no tolerance: their text must be equal.
struct CompareTolerances {
  Tolerance time{1e-9};
  Tolerance pose{1e-7};
  Tolerance joint{1e-7};
  Tolerance parameter{1e-7};
  Tolerance epsilon{1e-7};
  Tolerance clearance{1e-5};
  Tolerance residual{1e-9, 0.0, 1e-8};

  // The tolerance of a kind; nullptr for the exact kinds.
  const Tolerance* of(ColumnKind k) const;
  // Every abs, rel and floor multiplied by s ≥ 0 (0 asks for equal values everywhere).
  CompareTolerances scaled(double s) const;
};

// One cell of the comparison.
struct CellDeviation {
  std::size_t row = 0;       // data row index, 0-based (line row + 2 of each file)
  std::size_t column = 0;    // column index; for a missing row, the number of columns
  std::string column_name;   // "" for a missing row
  std::string a, b;          // the cells as written; for a missing row, "" on the shorter side
  double t = 0.0;            // the row's t (from a when a has the row, else from b)
  bool missing_row = false;  // one trajectory has no row `row`: the row counts differ
  bool exact = false;        // an exact column (phase, kind, contact, u emptiness, fc, modes)
  double deviation = 0.0;    // |a − b| of a numeric cell
  double tolerance = 0.0;    // abs + rel · max(|a|, |b|), applied to the cell
  double floor = 0.0;        // the floor of the column's tolerance
};

struct Comparison {
  std::size_t rows_a = 0, rows_b = 0;
  // Every cell holds the same value (and the row counts agree).
  bool identical = true;
  // The first cell, row by row and left to right, where the trajectories part beyond
  // tolerance; the first missing row when every common row agrees but the counts differ.
  std::optional<CellDeviation> first_difference;
  // When they agree: the numeric cell with the largest deviation / tolerance (none when
  // every numeric difference sits under a residual floor or there is none).
  std::optional<CellDeviation> largest;
  double largest_ratio = 0.0;  // its deviation / tolerance, ≤ 1
};

// Compares a with b, rows matched by index. Throws InputError when the two have different
// numbers of fingers (their columns cannot be matched).
Comparison compare_trajectories(const TrajectoryTable& a, const TrajectoryTable& b,
                                const CompareTolerances& tolerances = {});

}  // namespace fingergait::sim
