// Comparing two trajectories in time with per-column tolerances: the regression tests on
// contact trajectories and `fingergait compare`. The tables are trajectory.csv's, as its
// reader gives them (trajectory_csv.h).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fingergait/record/trajectory_csv.h"

namespace fingergait::record {

// A tolerance: numbers a and b agree when |a − b| ≤ abs + rel · max(|a|, |b|), or, when
// floor > 0, when |a| < floor and |b| < floor (used for the residual alone: two residuals
// that are both negligible agree whatever their ratio). abs = rel = floor = 0 is exact.
struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
  double floor = 0.0;
};

// The tolerance of each column kind (compare_trajectories compares in time, see below).
// Pose, joints and contact parameters come from CVODE with rtol 1e-10: a run at rtol 1e-9,
// with other steps, stays within 2e-8 of it on the shipped scenarios once interpolated, so
// 1e-7. ε and clearance are minima (over the grasp's facets, over pairs of bodies) with a
// kink wherever the minimiser changes, interpolated linearly: within 3e-4 and 2.1e-3 of the
// other run, so 1e-3 and 1e-2 (the clearance is also a Box2D float distance). Events must
// happen within 1e-7 s of each other. The residual is a small quantity whose digits are
// noise and which grows with rtol (2e-10 at 1e-10, 1.1e-8 at 1e-9 on the example), so it is
// only checked to stay negligible: both below 1e-7, or within 1e-8. The slip velocity is a rate
// of the state, interpolated as the state is (within 1.5e-12 between rtol 1e-9 and 1e-10 on a
// slide of the ellipse): 1e-6. The holding force is a minimum over LP bases, kinked where the
// optimal basis changes, interpolated linearly (within 4.5e-3, 3.2e-3 relative, on that
// slide): 1e-2 and 1e-2 relative. mu_critical is a root of the grasp's TSP polynomials in μ,
// kinked where the root that decides changes, so it is held like ε: 1e-3 and 1e-3 relative
// (an inf, no μ at all, must be inf on both sides, as the holding force's). phase, kind,
// contact, fc and modes have no tolerance: their text must be equal.
struct CompareTolerances {
  Tolerance time{1e-7};  // of events (abs alone is used)
  Tolerance pose{1e-7};
  Tolerance joint{1e-7};
  Tolerance parameter{1e-7};
  Tolerance epsilon{1e-3};
  Tolerance clearance{1e-2};
  Tolerance residual{1e-8, 0.0, 1e-7};
  Tolerance slip{1e-6};
  Tolerance holding_force{1e-2, 1e-2};
  Tolerance mu_critical{1e-3, 1e-3};
  Tolerance load{1e-2, 1e-2};  // grip_force and torquei, LP optima as the holding force

  // The tolerance of a kind; nullptr for the exact kinds.
  const Tolerance* of(ColumnKind k) const;
  // Every abs, rel and floor multiplied by s ≥ 0 (0 asks for equal values everywhere).
  CompareTolerances scaled(double s) const;
};

// One cell of the comparison.
struct CellDeviation {
  std::size_t row = 0;       // data row index, 0-based (line row + 2): of the file not
                             // interpolated, of the one where an event starts first
  std::size_t column = 0;    // column index; for a missing row, the number of columns
  std::string column_name;   // "" for a missing row
  std::string a, b;          // the cells as written; for a missing row, "" on the shorter side
  double t = 0.0;            // the row's t (from a when a has the row, else from b)
  bool missing_row = false;  // one trajectory has no row `row`: the row counts differ
  bool exact = false;        // an exact column (phase, kind, contact, u emptiness, fc, modes)
  double deviation = 0.0;    // |a − b| of a numeric cell
  double tolerance = 0.0;    // abs + rel · max(|a|, |b|), applied to the cell
  double floor = 0.0;        // the floor of the column's tolerance
  bool event = false;        // an event: a segment that starts or ends elsewhere or otherwise
  char interpolated = 0;     // 'a' or 'b': the side interpolated at the other's row time
};

// The largest deviation seen in a group of columns (events: the start times of matching
// segments; pose: x, y, theta; joints; u; epsilon; clearance; residual), where, and its
// tolerance there.
struct GroupDeviation {
  std::string group;
  double largest = 0.0;  // the largest |a − b| (for events: of times, s)
  double ratio = 0.0;    // largest / tolerance
  double t = 0.0;        // where it is
  std::size_t row = 0;   // at the row time of this row (of a or of b)
  std::string column;    // in which column
  double tolerance = 0.0;
  // Every cell of the group compared was below the tolerance's floor in both (the residuals
  // of two good runs): they agree, whatever the ratio to the floor, and the group is not the
  // comparison's `largest`.
  bool below_floor = false;
};

struct Comparison {
  std::size_t rows_a = 0, rows_b = 0;
  // Every cell holds the same value (and the row counts agree).
  bool identical = true;
  // The earliest cell (then the leftmost) where the trajectories part beyond tolerance; or
  // the event where they do; or, when one ends earlier, the first row of the longer after
  // the other's end (missing_row).
  std::optional<CellDeviation> first_difference;
  // When they agree: the numeric cell with the largest deviation / tolerance (none when
  // every numeric difference sits under a residual floor or there is none).
  std::optional<CellDeviation> largest;
  double largest_ratio = 0.0;  // its deviation / tolerance, ≤ 1
  // The largest deviation of each group compared (in the order events, pose, joints, u, slip,
  // epsilon, clearance, residual, holding_force; a group without a compared cell is left out).
  std::vector<GroupDeviation> groups;
  std::size_t events = 0;  // segments (runs between events) of the longer trajectory
  // The columns left out where a file of an older layout did not record them (a cell not
  // recorded, trajectory_csv.h: Cell::recorded, in a or in b), in column order.
  std::vector<std::string> not_recorded;
};

// Compares a with b in time. Each trajectory is cut into segments, runs of rows with the same
// phase, kind, contacts, fc and modes; a segment boundary is an event (a phase that ends, a
// root function, a finger that lifts or lands, a mode that changes). The segments must follow
// each other in the same order and states, and start within tolerances.time of each other;
// where they do not, the trajectories part at the earlier of the two starts (an event in one
// and not the other names the first discrete column that differs there). Then, in every
// segment both have, each row of either file is compared, column by column, with the other
// file at the same time (rows within tolerances.time of an event that the other places just
// before or after are skipped):
//   * in a roll or a slide, pose, joints, u and vt by the Lagrange interpolant through the 6
//     rows of distinct times nearest (fewer in a shorter phase; a u or a joint unwrapped
//     across 2π, and compared modulo 2π: a gait's path may carry a joint across ±π), over
//     the whole phase — its state is smooth across its events; the error of this interpolant
//     on the circle roll's closed-form motion is bounded in the tests;
//   * ε, clearance, residual, holding_force and mu_critical (kinked), and everything in a gait
//     (piecewise linear in time between the path's samples), linearly within the segment;
//   * a clearance of inf (no pair) by its value at the same time, exactly;
//   * a cell not recorded (an older layout: mu_critical, say) not at all, on either side: its
//     column is named in not_recorded.
// The first difference is the earliest, the leftmost column of equal times. Throws
// InputError when the two have different numbers of fingers (their columns cannot be
// matched).
Comparison compare_trajectories(const TrajectoryTable& a, const TrajectoryTable& b,
                                const CompareTolerances& tolerances = {});

// The value of a numeric column at time t as compare_trajectories takes it: interpolated as
// described above in the segment whose time span holds t (the first of two that meet at t).
// Throws std::invalid_argument for a column out of range or a t in no segment's span.
double interpolate_at(const TrajectoryTable& table, std::size_t column, double t);

}  // namespace fingergait::record
